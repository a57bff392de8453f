"""Low-level programs: text and data forms, round trips, typed errors (no simulation)."""
import subprocess
import sys

import pytest
from hypothesis import given, settings, strategies as st

from fbcli.errors import RobotError
from fbcli.robot import Op, Program, Target
from fbcli.robot.urdf import DATA, pa10_urdf

SEEDS = {
    "store": "OPEN / MOVE grasp(object) speed / CLOSE force / MOVE place(place.x, place.y, place.z) speed / "
             "WAIT / OPEN / DEPART 0.10 speed",
    "pick": "OPEN / MOVE grasp(object) speed / CLOSE force / DEPART 0.15 speed / WAIT",
    "give": "OPEN / MOVE grasp(object) speed / CLOSE force / MOVE place(place.x, place.y, place.z) speed / "
            "WAIT / OPEN / DEPART 0.10 speed",
    "press": "MOVE above(button) speed / PRESS force speed / WAIT / DEPART 0.10 speed",
    "home": "HOME speed",
}


@pytest.mark.parametrize("task", sorted(SEEDS))
def test_seed_programs_round_trip(task):
    prog = Program.parse(SEEDS[task])
    assert Program.parse(prog.to_text()) == prog
    assert Program.from_data(prog.to_data()) == prog
    assert len(prog.to_text().splitlines()) == len(prog.steps)


def test_store_is_the_papers_six_steps_around_the_feedback_window():
    prog = Program.parse(SEEDS["store"])
    before, after = prog.split()
    assert [s.op for s in before] == [Op.OPEN, Op.MOVE, Op.CLOSE, Op.MOVE]
    assert [s.op for s in after] == [Op.OPEN, Op.DEPART]
    assert before[1].target is Target.GRASP and before[3].target is Target.PLACE
    assert before[3].target_args == ("place.x", "place.y", "place.z")
    assert after[1].args == (0.10, "speed")
    assert prog.parameters() == ("object", "speed", "force", "place.x", "place.y", "place.z")


def test_text_form_with_comments_and_numbers():
    prog = Program.parse("# store\nOPEN\nMOVE place(0.1, 0.2, 0.03) 0.5  # fixed place\nCLOSE 12\n")
    assert prog.steps[1].target_args == (0.1, 0.2, 0.03)
    assert prog.steps[1].args == (0.5,)
    assert prog.to_data()[2] == {"op": "CLOSE", "force": 12.0}


@pytest.mark.parametrize("bad", ["JUMP 3", "CLOSE", "MOVE speed", "MOVE grasp(a, b) speed", "MOVE elsewhere(x) speed",
                                 "DEPART 0.1", "OPEN now", "WAIT\nWAIT", "PRESS force sp!eed"])
def test_bad_programs_raise_robot_error_in_both_languages(bad):
    with pytest.raises(RobotError) as e:
        Program.parse(bad)
    assert e.value.message("en") and e.value.message("es") and e.value.message("en") != e.value.message("es")


def test_bad_data_form_raises_robot_error():
    for data in ([{"op": "MOVE", "speed": 1.0}], [{"op": "CLOSE"}], [{"op": "OPEN", "target": "grasp"}], {"op": "OPEN"}):
        with pytest.raises(RobotError):
            Program.from_data(data)


names = st.sampled_from(["speed", "force", "place.x", "object", "button"])
args = st.one_of(names, st.floats(min_value=-10, max_value=10, allow_nan=False).map(lambda v: round(v, 4)))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(
    st.just("OPEN"), st.just("WAIT"),
    args.map(lambda a: f"CLOSE {a}"), args.map(lambda a: f"HOME {a}"),
    st.tuples(st.sampled_from(["APPROACH", "DEPART", "PRESS"]), args, args).map(lambda t: f"{t[0]} {t[1]} {t[2]}"),
    st.tuples(args, args, args, args).map(lambda t: f"MOVE place({t[0]}, {t[1]}, {t[2]}) {t[3]}"),
    st.tuples(names, args).map(lambda t: f"MOVE grasp({t[0]}) {t[1]}")), max_size=8))
def test_any_program_round_trips(lines):
    if lines.count("WAIT") > 1:
        return
    prog = Program.parse("\n".join(lines))
    assert Program.parse(prog.to_text()) == prog
    assert Program.from_data(prog.to_data()) == prog


def test_committed_urdf_is_the_generated_one():
    assert DATA.read_text() == pa10_urdf()


def test_importing_program_does_not_import_pybullet():
    code = "import sys; from fbcli.robot import Program, StepResult; print('pybullet' in sys.modules)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.stdout.strip() == "False", r.stderr
