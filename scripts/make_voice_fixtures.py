#!/usr/bin/env python3
"""Make every speech fixture set in tests/data/voice/ (docs/voice.md, "Fixtures").

    python3 scripts/make_voice_fixtures.py            # all three sets
    python3 scripts/make_voice_fixtures.py natural    # one: espeak | natural | people
    python3 scripts/make_voice_fixtures.py --install  # first apt-get install what is missing (root)

Three sets, each with a manifest.tsv (file, utterance, expected, voice, wpm, part):
  espeak   tests/data/voice/*.wav          espeak-ng, 6 voices, 115-130 wpm (committed)
  natural  tests/data/voice/natural/*.wav  flite (slt, rms, awb), festival diphone (kal, ked)
                                           and festival HTS (slt), duration stretch 0.9-1.15
                                           (generated: not committed, `make voice-fixtures`)
  people   tests/data/voice/people/*.wav   recordings of real people saying other things (and one
                                           the grammar has since learnt: NOW_IN_GRAMMAR), from
                                           the test data of the pocketsphinx source package on
                                           PyPI (committed; `pip download` fetches it again)
`part` is "calib" or "held": the held part never enters calibration (fbcli/voice/calibrate.py)
and the figures on it are reported apart (bench/voice.py).

Each utterance is synthesised by espeak-ng with one of several voices and speeds
(rotating, so every kind of utterance is heard in more than one voice), converted by
sox to 16 kHz mono 16-bit, trimmed of silence and padded with 0.3 s either side.
The manifest (tab-separated) gives file, utterance, the expected intent as a JSON
subset (every key given must match the parsed intent; "REJECT" = out of grammar:
must be refused), voice and speed (words per minute; for flite/festival 100 x the
duration stretch). The output (sox without dither, -D) is the same for a given
espeak-ng and sox; the committed WAVs let CI run without either.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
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


# Out-of-grammar sentences for the natural set beyond the 30 above: short phrases that share
# words or sounds with the command language (numbers, units, "fine", "left", card names), the
# kind of thing real speech turned into commands before (docs/voice.md).
MORE_OOG: list[tuple[str, str]] = [
    ("oog_cards_ten", "ten of clubs"), ("oog_cards_queen", "four queen of hearts"),
    ("oog_cards_seven", "seven of spades"), ("oog_five_five", "five five"),
    ("oog_forward", "go forward ten meters"), ("oog_three_miles", "three miles to the north"),
    ("oog_left_turn", "turn left at the lights"), ("oog_fine_thanks", "fine thanks and you"),
    ("oog_more_tea", "more tea please"), ("oog_meter_long", "it is a metre long"),
    ("oog_upstairs", "go upstairs now"), ("oog_nine_five", "nine to five"),
    ("oog_closer_look", "take a closer look at this"), ("oog_hand_it", "hand it in tomorrow"),
    ("oog_press_release", "read the press release"), ("oog_slow_train", "the slow train is late"),
    ("oog_much_better", "much better than before"), ("oog_right_now", "right now i am busy"),
    ("oog_higher_prices", "prices are higher this year"), ("oog_push_it", "push it to the limit"),
    ("oog_put_off", "put off the meeting until friday"), ("oog_numbers", "one two three four five"),
    ("oog_box_office", "the box office opens at ten"), ("oog_table_tennis", "let us play table tennis"),
    ("oog_stop_sign", "there is a stop sign ahead"), ("oog_okay_so", "okay so what now"),
    ("oog_hammer_time", "it is hammer time"), ("oog_cube_root", "the cube root of eight"),
    ("oog_shelf_life", "the shelf life is short"), ("oog_faster_internet", "we need faster internet"),
]

# Near misses the grammar has since learnt to say ("forward" became a direction word): still made
# under their first name (file names and the rotation of voices and parts unchanged), expected as
# what the parser now makes of them. Acting on them is right; a 10 m move is risky (act_risky).
NOW_IN_GRAMMAR: dict[str, dict] = {
    "go forward ten meters": {"kind": "correction", "feedback": "position", "axis": "y", "direction": 1,
                              "amount": {"value": 10, "unit": "m"}},
}

NATURAL_VOICES = (("flite", "slt"), ("festival", "kal_diphone"), ("flite", "rms"),
                  ("festival", "cmu_us_slt_arctic_hts"), ("flite", "awb"), ("festival", "ked_diphone"))
STRETCHES = (1.0, 0.9, 1.1, 1.0, 1.15, 0.95, 1.05)

# Recordings of people in the pocketsphinx source package's test data (BSD licence; the
# librivox ones are public-domain audiobook readings): path in the package, what is said.
PEOPLE_PACKAGE = "pocketsphinx==5.1.1"
PEOPLE: tuple[tuple[str, str], ...] = (
    ("test/data/cards/001.wav", "ten of clubs"),
    ("test/data/cards/002.wav", "four queen of clubs"),
    ("test/data/cards/003.wav", "seven of clubs"),
    ("test/data/cards/004.wav", "five five"),
    ("test/data/cards/005.wav", "eight of spades four of clubs seven of hearts"),
    ("test/data/goforward.raw", "go forward ten meters"),
    ("test/data/numbers.raw", "(numbers)"),
    ("test/data/something.raw", "(a sentence)"),
    ("test/data/tidigits/dhd.2934z.raw", "two nine three four zero"),
    ("test/data/vad/test-audio.raw", "(a word)"),
    ("test/data/vad/leak-test.wav", "(speech, 8 kHz)"),
    ("test/data/forever/input_2_16k.wav", "(speech)"),
    ("test/data/forever/input_4_16k.wav", "(speech)"),
    ("test/data/librivox/sense_and_sensibility_01_austen_64kb-0870.wav",
     "and mister john dashwood had then leisure to consider how much there might be prudently in his power to do for them"),
    ("test/data/librivox/sense_and_sensibility_01_austen_64kb-0880.wav", "he was not an ill disposed young man"),
    ("test/data/librivox/sense_and_sensibility_01_austen_64kb-0890.wav",
     "unless to be rather cold hearted and rather selfish is to be ill disposed"),
    ("test/data/librivox/sense_and_sensibility_01_austen_64kb-0920.wav",
     "had he married a more amiable woman he might have been made still more respectable than he was"),
    ("test/data/librivox/sense_and_sensibility_01_austen_64kb-0930.wav", "he might even have been made amiable himself"),
    ("test/regression/chan3.wav", "(speech, 11 kHz)"),
)
PIECE_MAX = 4.0      # seconds: longer recordings are also cut at their pauses into pieces this long at most
TOOLS = {"espeak": ("espeak-ng", "sox"), "natural": ("flite", "festival", "text2wave", "sox"), "people": ("sox",)}
DEBIAN = {"espeak-ng": "espeak-ng", "sox": "sox", "flite": "flite", "festival": "festival", "text2wave": "festival"}
FESTIVAL_VOICES = ("festvox-kallpc16k", "festvox-kdlpc16k", "festvox-us-slt-hts")   # kal, ked; slt HTS


def part_of(index: int) -> str:
    """Every third utterance of a set is held out of calibration."""
    return "held" if index % 3 == 2 else "calib"


def held_utterances() -> dict[str, tuple[str, ...]]:
    """What the held part of each set says (its `part` as the make_* functions give it), by set:
    read from the plan here, so a set need not have been generated (scripts/spoken_forms.py
    leaves these sentences out of what the spoken grammar is derived from)."""
    natural = [text for _, text, _ in UTTERANCES] + [text for _, text in MORE_OOG]
    return {"espeak": tuple(text for i, (_, text, _) in enumerate(UTTERANCES) if part_of(i) == "held"),
            "natural": tuple(text for i, text in enumerate(natural) if part_of(i) == "held"),
            "people": tuple(said for i, (_, said) in enumerate(PEOPLE) if part_of(i) == "held")}


def expected_json(expected) -> str:
    return expected if isinstance(expected, str) else json.dumps(expected, sort_keys=True)


def sox_to_fixture(src: Path, dest: Path, *, raw: bool = False, trim: bool = True) -> None:
    """16 kHz mono 16-bit, no dither (-D: the same bytes every run), silence trimmed, 0.3 s padding."""
    fmt = ["-t", "raw", "-r", "16000", "-e", "signed-integer", "-b", "16", "-c", "1"] if raw else []
    effects = (["silence", "1", "0.02", "0.5%", "reverse", "silence", "1", "0.02", "0.5%", "reverse",
                "pad", "0.3", "0.3"] if trim else [])
    subprocess.run(["sox", "-D", *fmt, str(src), "-r", "16000", "-c", "1", "-b", "16", "-e", "signed-integer",
                    str(dest), *effects], check=True)


def synth(text: str, voice: str, wpm: int, dest: Path, tmp: Path) -> None:
    raw = tmp / "raw.wav"
    subprocess.run(["espeak-ng", "-v", voice, "-s", str(wpm), "-w", str(raw), text], check=True)
    sox_to_fixture(raw, dest)


def write_manifest(out: Path, rows: list[str]) -> None:
    (out / "manifest.tsv").write_text("\n".join(["file\tutterance\texpected\tvoice\twpm\tpart", *rows]) + "\n",
                                      encoding="utf-8")


def make_espeak(out: Path) -> int:
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("*.wav"):
        old.unlink()
    rows = []
    with tempfile.TemporaryDirectory() as td:
        for i, (stem, text, expected) in enumerate(UTTERANCES):
            voice, wpm = VOICES[i % len(VOICES)], SPEEDS[(i // len(VOICES) + i) % len(SPEEDS)]
            synth(text, voice, wpm, out / f"{stem}.wav", Path(td))
            rows.append(f"{stem}.wav\t{text}\t{expected_json(expected)}\t{voice}\t{wpm}\t{part_of(i)}")
    write_manifest(out, rows)
    return len(rows)


def _festival_script(items: list[tuple[str, str, float, Path]]) -> str:
    lines = []
    for text, voice, stretch, dest in items:
        quoted = text.replace("\\", " ").replace('"', " ")
        lines.append(f"(voice_{voice})")
        lines.append(f"(Parameter.set 'Duration_Stretch {stretch})")
        lines.append(f'(utt.save.wave (utt.synth (Utterance Text "{quoted}")) "{dest}" \'riff)')
    return "\n".join(lines) + "\n"


def make_natural(out: Path, jobs: int | None = None) -> int:
    """flite and festival voices; the synthesisers and sox run `jobs` at a time (one per core):
    each file is made by the same commands as one at a time, so the bytes do not change."""
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("*.wav"):
        old.unlink()
    jobs = jobs or max(1, min(4, os.cpu_count() or 1))
    items = [(stem, text, expected) for stem, text, expected in UTTERANCES]
    items += [(stem, text, NOW_IN_GRAMMAR.get(text, REJECT)) for stem, text in MORE_OOG]
    rows, festival, commands = [], [], []
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        plan = []
        for i, (stem, text, expected) in enumerate(items):
            (engine, voice), stretch = NATURAL_VOICES[i % len(NATURAL_VOICES)], STRETCHES[i % len(STRETCHES)]
            raw = tmp / f"{stem}.raw.wav"
            if engine == "flite":
                commands.append(["flite", "-voice", voice, "--setf", f"duration_stretch={stretch}", "-t", text,
                                 "-o", str(raw)])
            else:
                festival.append((text, voice, stretch, raw))
            plan.append((stem, text, expected, f"{engine}:{voice}", stretch, raw, part_of(i)))
        for k in range(jobs):                         # festival's utterances in `jobs` batches
            batch = festival[k::jobs]
            if batch:
                script = tmp / f"synth{k}.scm"
                script.write_text(_festival_script(batch), encoding="utf-8")
                commands.append(["festival", "--batch", str(script)])
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            list(pool.map(lambda cmd: subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL), commands))
            list(pool.map(lambda p: sox_to_fixture(p[5], out / f"{p[0]}.wav"), plan))
        for stem, text, expected, voice, stretch, raw, part in plan:
            rows.append(f"{stem}.wav\t{text}\t{expected_json(expected)}\t{voice}\t{round(stretch * 100)}\t{part}")
    write_manifest(out, rows)
    return len(rows)


def _pieces(samples, rate: int = 16000):
    """Cut a long recording at its pauses into pieces of at most PIECE_MAX s (each >= 0.8 s of sound).

    A pause is a run of 10 ms frames 20 dB or more below the recording's loud frames.
    """
    import numpy as np
    frame = rate // 100
    n = len(samples) // frame
    power = (samples[: n * frame].astype(np.float64).reshape(n, frame) ** 2).mean(axis=1)
    db = 10 * np.log10(power + 1e-9)
    quiet = db < np.percentile(db, 90) - 20
    pieces, start, last_quiet = [], 0, None
    for i in range(n):
        if quiet[i]:
            last_quiet = i
        if (i - start) / 100 >= PIECE_MAX:
            cut = last_quiet if last_quiet is not None and last_quiet > start + 80 else i
            pieces.append((start, cut))
            start, last_quiet = cut, None
    if (n - start) >= 80:
        pieces.append((start, n))
    return [samples[a * frame: b * frame] for a, b in pieces if b - a >= 80]


def make_people(out: Path, cache: Path) -> int:
    import tarfile
    import numpy as np
    import wave
    cache.mkdir(parents=True, exist_ok=True)
    tarballs = sorted(cache.glob("pocketsphinx-*.tar.gz"))
    if not tarballs:
        subprocess.run([sys.executable, "-m", "pip", "download", "--no-deps", "--no-binary", ":all:",
                        "-d", str(cache), PEOPLE_PACKAGE], check=True)
        tarballs = sorted(cache.glob("pocketsphinx-*.tar.gz"))
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("*.wav"):
        old.unlink()
    rows = []
    with tarfile.open(tarballs[-1]) as tar, tempfile.TemporaryDirectory() as td:
        root = tar.getnames()[0].split("/")[0]
        for index, (path, said) in enumerate(PEOPLE):     # a recording's pieces share its part
            member = tar.getmember(f"{root}/{path}")
            src = Path(td) / Path(path).name
            src.write_bytes(tar.extractfile(member).read())
            name = Path(path).stem
            stem = "people_" + (f"librivox_{name[-4:]}" if "librivox" in path else name.replace(".", "_").replace("-", "_"))
            dest = out / f"{stem}.wav"
            sox_to_fixture(src, dest, raw=path.endswith(".raw"), trim=False)
            rows.append(f"{dest.name}\t{said}\t{expected_json(NOW_IN_GRAMMAR.get(said, REJECT))}\tperson:{path}\t0\t"
                        f"{part_of(index)}")
            with wave.open(str(dest)) as w:
                samples = np.frombuffer(w.readframes(w.getnframes()), dtype="<i2")
            if len(samples) / 16000 > PIECE_MAX + 0.5:
                for k, piece in enumerate(_pieces(samples)):
                    name = f"{stem}_p{k + 1}.wav"
                    with wave.open(str(out / name), "wb") as w:
                        w.setnchannels(1)
                        w.setsampwidth(2)
                        w.setframerate(16000)
                        w.writeframes(piece.astype("<i2").tobytes())
                    rows.append(f"{name}\t(piece {k + 1} of {dest.name})\tREJECT\tperson:{path}\t0\t{part_of(index)}")
    write_manifest(out, rows)
    return len(rows)


def install_missing(sets: list[str]) -> None:
    """apt-get install the synthesisers a set needs (as root, where apt-get exists)."""
    need = sorted({DEBIAN[t] for s in sets for t in TOOLS[s] if shutil.which(t) is None})
    voices = Path("/usr/share/festival/voices")
    if "natural" in sets and not all((voices / v).exists() for v in
                                     ("english/kal_diphone", "english/ked_diphone", "us/cmu_us_slt_arctic_hts")):
        need += list(FESTIVAL_VOICES)
    if not need or shutil.which("apt-get") is None or os.geteuid() != 0:
        return
    cmd = ["apt-get", "install", "-y", "-q", "--no-install-recommends", *need]
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    if subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, env=env).returncode != 0:
        subprocess.run(["apt-get", "update", "-q"], check=False, stdout=subprocess.DEVNULL, env=env)
        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, env=env)


def main(argv: list[str]) -> int:
    install = "--install" in argv
    sets = [a for a in argv if not a.startswith("-")] or ["espeak", "natural", "people"]
    unknown = [s for s in sets if s not in TOOLS]
    if unknown:
        print(f"make_voice_fixtures: unknown set {unknown[0]!r} (espeak, natural, people)", file=sys.stderr)
        return 2
    if install:
        install_missing(sets)
    for s in sets:
        missing = [t for t in TOOLS[s] if shutil.which(t) is None]
        if missing:
            print(f"make_voice_fixtures: {missing[0]} is not installed (apt-get install -y "
                  f"{' '.join(sorted({DEBIAN[t] for t in missing}))}; or run with --install as root)", file=sys.stderr)
            return 1
    for s in sets:
        if s == "espeak":
            n, where = make_espeak(OUT), OUT
        elif s == "natural":
            n, where = make_natural(OUT / "natural"), OUT / "natural"
        else:
            n, where = make_people(OUT / "people", OUT / ".cache"), OUT / "people"
        total = sum(p.stat().st_size for p in where.glob("*.wav"))
        print(f"{s}: wrote {n} WAVs ({total / 1e6:.2f} MB) and manifest.tsv to {where}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
