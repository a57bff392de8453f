#!/usr/bin/env python3
"""Regenerate the speech fixtures in tests/data/voice/ with espeak-ng and sox.

    apt-get install -y espeak-ng sox        # Debian/Ubuntu (brew install espeak-ng sox)
    python3 scripts/make_voice_fixtures.py  # rewrites tests/data/voice/*.wav and manifest.tsv

Each utterance is synthesised by espeak-ng with one of several voices and speeds
(rotating, so every kind of utterance is heard in more than one voice), converted by
sox to 16 kHz mono 16-bit, trimmed of silence and padded with 0.3 s either side.
The manifest (tab-separated) gives file, utterance, the expected intent as a JSON
subset (every key given must match the parsed intent; "REJECT" = out of grammar:
must be refused), voice and speed. The output (sox without dither, -D) is the same for a given
espeak-ng and sox; the committed WAVs let CI run without either.
"""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "tests" / "data" / "voice"

VOICES = ("en-us+f2", "en-us+f5", "en-us+m5", "en-us+m6", "en-us+f3", "en-us")
SPEEDS = (120, 115, 125, 120, 130, 115, 125)


def C(task, obj=None, place=None, region=None):
    d = {"kind": "command", "task": task, "object": obj, "lang": "en"}
    d["destination"] = None if place is None else {"place": place, "region": region}
    return d


def P(axis, direction, level):
    return {"kind": "correction", "feedback": "position", "axis": axis, "direction": direction,
            "level": level, "amount": None, "elliptical": False, "lang": "en"}


def A(axis, direction, level):
    return {"kind": "correction", "feedback": "accuracy", "axis": axis, "direction": direction,
            "level": level, "amount": None, "elliptical": False, "lang": "en"}


def E(level=None):
    d = {"kind": "correction", "elliptical": True, "feedback": None, "axis": None, "direction": None,
         "lang": "en"}
    if level is not None:
        d["level"] = level
    return d


OK = {"kind": "approval", "lang": "en"}


def M(action, arg=None):
    return {"kind": "meta", "action": action, "arg": arg, "lang": "en"}


REJECT = "REJECT"

# (stem, utterance, expected)
UTTERANCES: list[tuple[str, str, object]] = [
    # commands: every task, every object, every place and region
    ("cmd_store_screwdriver_shelf", "put the screwdriver on the shelf", C("store", "screwdriver", "shelf")),
    ("cmd_store_wrench_box", "store the wrench in the box", C("store", "wrench", "box")),
    ("cmd_store_hammer_table", "place the hammer on the table", C("store", "hammer", "table")),
    ("cmd_store_pliers_far", "put the pliers at the other end of the table", C("store", "pliers", "table", "far_end")),
    ("cmd_store_cube_middle", "put the cube in the middle of the table", C("store", "cube", "table", "middle")),
    ("cmd_store_screwdriver_left", "leave the screwdriver on the left side of the table",
     C("store", "screwdriver", "table", "left")),
    ("cmd_store_wrench_right", "put the wrench at the right end of the table", C("store", "wrench", "table", "right")),
    ("cmd_store_hammer_near", "place the hammer at the near end of the table",
     C("store", "hammer", "table", "near_end")),
    ("cmd_store_block_bin", "put the block in the bin", C("store", "cube", "box")),
    ("cmd_store_pliers_shelf", "store the pliers on the shelf", C("store", "pliers", "shelf")),
    ("cmd_store_screwdriver_far", "put the screwdriver at the far end of the table",
     C("store", "screwdriver", "table", "far_end")),
    ("cmd_pick_cube", "pick up the cube", C("pick", "cube")),
    ("cmd_pick_hammer", "take the hammer", C("pick", "hammer")),
    ("cmd_pick_pliers", "grab the pliers", C("pick", "pliers")),
    ("cmd_pick_screwdriver", "pick up the screwdriver", C("pick", "screwdriver")),
    ("cmd_give_wrench", "give me the wrench", C("give", "wrench")),
    ("cmd_give_screwdriver", "hand me the screwdriver", C("give", "screwdriver")),
    ("cmd_give_block", "bring me the block", C("give", "cube")),
    ("cmd_press_button", "press the button", C("press", "button")),
    ("cmd_push_button", "push the button", C("press", "button")),
    ("cmd_home", "go home", C("home")),
    # position corrections: x at every level, both directions, several word orders
    ("pos_x_l1", "a tiny bit more to the left", P("x", -1, 1)),
    ("pos_x_r1", "just a touch more to the right", P("x", 1, 1)),
    ("pos_x_l2", "a little more to the left", P("x", -1, 2)),
    ("pos_x_r2", "a little bit more to the right", P("x", 1, 2)),
    ("pos_x_r2b", "slightly more to the right", P("x", 1, 2)),
    ("pos_x_l3", "more to the left", P("x", -1, 3)),
    ("pos_x_r3", "more to the right", P("x", 1, 3)),
    ("pos_x_r4", "much more to the right", P("x", 1, 4)),
    ("pos_x_l4", "a lot more to the left", P("x", -1, 4)),
    ("pos_x_l5", "very much more to the left", P("x", -1, 5)),
    ("pos_x_r5", "a great deal more to the right", P("x", 1, 5)),
    ("pos_x_left_a_bit", "to the left a bit", P("x", -1, 2)),
    ("pos_x_move_it", "move it a little to the left", P("x", -1, 2)),
    ("pos_x_right_a_bit", "right a bit", P("x", 1, 2)),
    # y
    ("pos_y_closer3", "closer", P("y", -1, 3)),
    ("pos_y_closer2", "a little closer", P("y", -1, 2)),
    ("pos_y_closer1", "a tiny bit closer", P("y", -1, 1)),
    ("pos_y_farther3", "farther", P("y", 1, 3)),
    ("pos_y_farther4", "much farther", P("y", 1, 4)),
    ("pos_y_farther5", "very much farther", P("y", 1, 5)),
    ("pos_y_nearer2", "a bit nearer", P("y", -1, 2)),
    # z
    ("pos_z_higher3", "higher", P("z", 1, 3)),
    ("pos_z_lower2", "a little lower", P("z", -1, 2)),
    ("pos_z_higher4", "much higher", P("z", 1, 4)),
    ("pos_z_lower1", "a tiny bit lower", P("z", -1, 1)),
    ("pos_z_up_a_bit", "up a bit", P("z", 1, 2)),
    ("pos_z_lower5", "very much lower", P("z", -1, 5)),
    # ellipsis
    ("ell_more", "more", E()),
    ("ell_much_more", "much more", E(4)),
    ("ell_little_more", "a little more", E(2)),
    ("ell_even_more", "even more", E()),
    ("ell_bit_more", "a bit more", E(2)),
    # accuracy: speed
    ("spd_more_slowly", "more slowly", A("speed", -1, 3)),
    ("spd_slower", "slower", A("speed", -1, 3)),
    ("spd_faster", "faster", A("speed", 1, 3)),
    ("spd_much_faster", "much faster", A("speed", 1, 4)),
    ("spd_little_slower", "a little slower", A("speed", -1, 2)),
    ("spd_not_so_fast", "not so fast", A("speed", -1, 2)),
    ("spd_not_so_slowly", "not so slowly", A("speed", 1, 2)),
    ("spd_much_more_quickly", "much more quickly", A("speed", 1, 4)),
    ("spd_tiny_faster", "a tiny bit faster", A("speed", 1, 1)),
    ("spd_very_much_slower", "very much slower", A("speed", -1, 5)),
    ("spd_slow_down", "slow down", {"kind": "correction", "feedback": "accuracy", "axis": "speed", "direction": -1}),
    ("spd_speed_up", "speed up", {"kind": "correction", "feedback": "accuracy", "axis": "speed", "direction": 1}),
    # accuracy: force
    ("frc_more_care", "with more care", A("force", -1, 3)),
    ("frc_press_more_care", "press with more care", A("force", -1, 3)),
    ("frc_harder", "harder", A("force", 1, 3)),
    ("frc_press_harder", "press harder", A("force", 1, 3)),
    ("frc_little_harder", "a little harder", A("force", 1, 2)),
    ("frc_much_harder", "much harder", A("force", 1, 4)),
    ("frc_less_force", "with less force", A("force", -1, 3)),
    ("frc_more_carefully", "more carefully", A("force", -1, 3)),
    ("frc_gently", "gently", {"kind": "correction", "feedback": "accuracy", "axis": "force", "direction": -1}),
    # quantitative
    ("qty_three_cm_left", "three centimeters to the left",
     {"kind": "correction", "feedback": "position", "axis": "x", "direction": -1,
      "amount": {"value": 3, "unit": "cm"}}),
    ("qty_ten_percent_faster", "ten percent faster",
     {"kind": "correction", "feedback": "accuracy", "axis": "speed", "direction": 1,
      "amount": {"value": 10, "unit": "%"}}),
    # approvals
    ("ok_ok", "ok", OK),
    ("ok_okay", "okay", OK),
    ("ok_good", "good", OK),
    ("ok_perfect", "perfect", OK),
    ("ok_thats_right", "that's right", OK),
    ("ok_thats_fine", "that's fine", OK),
    ("ok_great", "great", OK),
    ("ok_yes", "yes", OK),
    ("ok_exactly", "exactly", OK),
    # meta
    ("meta_help", "help", M("help")),
    ("meta_undo", "undo", M("undo")),
    ("meta_stop", "stop", M("stop")),
    ("meta_repeat", "repeat", M("repeat")),
    # out of grammar: must be refused, never acted on
    ("oog_time", "what time is it", REJECT),
    ("oog_lights", "turn on the lights", REJECT),
    ("oog_hello", "hello how are you", REJECT),
    ("oog_weather", "what is the weather like today", REJECT),
    ("oog_mother", "call my mother", REJECT),
    ("oog_door", "open the door please", REJECT),
    ("oog_music", "play some music", REJECT),
    ("oog_coffee", "i would like a cup of coffee", REJECT),
    ("oog_station", "where is the nearest station", REJECT),
    ("oog_name", "my name is not important", REJECT),
    # more of them, for calibrating the confidence: everyday requests, and near misses that
    # share words with the command language (added later: the rotation above is unchanged)
    ("oog_alarm", "set an alarm for seven", REJECT),
    ("oog_news", "read me the news", REJECT),
    ("oog_kettle", "put the kettle on", REJECT),
    ("oog_car", "move the car to the garage", REJECT),
    ("oog_morning", "good morning everybody", REJECT),
    ("oog_taxi", "can you call a taxi", REJECT),
    ("oog_window", "close the window", REJECT),
    ("oog_joke", "tell me a joke", REJECT),
    ("oog_sugar", "a little more sugar in my tea", REJECT),
    ("oog_dog", "take the dog for a walk", REJECT),
    ("oog_email", "send an email to my boss", REJECT),
    ("oog_weekend", "what are you doing this weekend", REJECT),
    ("oog_milk", "we need to buy some milk", REJECT),
    ("oog_train", "the train leaves at nine", REJECT),
    ("oog_volume", "turn the volume down", REJECT),
    ("oog_birthday", "happy birthday to you", REJECT),
    ("oog_keys", "where did i leave my keys", REJECT),
    ("oog_lunch", "let us have lunch together", REJECT),
    ("oog_lamp", "switch off the lamp in the kitchen", REJECT),
    ("oog_football", "who won the football match", REJECT),
]


def synth(text: str, voice: str, wpm: int, dest: Path, tmp: Path) -> None:
    raw = tmp / "raw.wav"
    subprocess.run(["espeak-ng", "-v", voice, "-s", str(wpm), "-w", str(raw), text], check=True)
    subprocess.run(["sox", "-D", str(raw), "-r", "16000", "-c", "1", "-b", "16", "-e", "signed-integer", str(dest),
                    "silence", "1", "0.02", "0.5%", "reverse", "silence", "1", "0.02", "0.5%", "reverse",
                    "pad", "0.3", "0.3"], check=True)


def main() -> int:
    for tool in ("espeak-ng", "sox"):
        if shutil.which(tool) is None:
            print(f"make_voice_fixtures: {tool} is not installed (apt-get install -y espeak-ng sox)",
                  file=sys.stderr)
            return 1
    OUT.mkdir(parents=True, exist_ok=True)
    for old in OUT.glob("*.wav"):
        old.unlink()
    rows = ["file\tutterance\texpected\tvoice\twpm"]
    with tempfile.TemporaryDirectory() as td:
        for i, (stem, text, expected) in enumerate(UTTERANCES):
            voice, wpm = VOICES[i % len(VOICES)], SPEEDS[(i // len(VOICES) + i) % len(SPEEDS)]
            name = f"{stem}.wav"
            synth(text, voice, wpm, OUT / name, Path(td))
            exp = expected if isinstance(expected, str) else json.dumps(expected, sort_keys=True)
            rows.append(f"{name}\t{text}\t{exp}\t{voice}\t{wpm}")
    (OUT / "manifest.tsv").write_text("\n".join(rows) + "\n", encoding="utf-8")
    total = sum(p.stat().st_size for p in OUT.glob("*.wav"))
    print(f"wrote {len(UTTERANCES)} WAVs ({total / 1e6:.2f} MB) and manifest.tsv to {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
