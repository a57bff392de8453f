"""fbcli/robot/control.py without a simulator: the control loop's turn between two steps."""
from fbcli.robot.control import Control


def test_the_control_loop_never_re_enters_the_applier():
    ctl = Control()
    calls = []

    def apply():
        calls.append(len(calls))
        ctl.between_steps()          # a step taken while applying: it only listens
    ctl.apply_queued = apply
    ctl.between_steps()
    ctl.between_steps()
    assert calls == [0, 1]
