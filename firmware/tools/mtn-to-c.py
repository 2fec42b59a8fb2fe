#!/usr/bin/env python3
"""Converts a RoboPlus Motion file (.mtn) and a motion map into the C motion book that the cm530
board plays (firmware/include/pfnav_motion.h).

    firmware/tools/mtn-to-c.py MOTIONS.mtn MAP.map -o book.c

The .mtn file is the text one RoboPlus Motion saves (type=motion, version=1.01): enable= and
motor_type= with a value per servo id 0..25, then pages between page_begin and page_end, numbered
from 1 in file order, each with name=, compliance=, play_param=NEXT EXIT REPEAT SPEED INERTIA and
step= lines (26 positions 0..1023, the pause and the move time in seconds). The map says which
pages play pfnav's nine motions (docs/body-bus.md, "The CM-530's motions"):

    walk_short   page=3 pages=4 mm_per_page=25
    turn_left    page=RT deg_per_page=15
    pan          servo=19

A page is named by its number or its name (a name used twice must be given by number). Errors
read FILE:LINE: error: MESSAGE and exit 1; nothing is written then.
"""
import argparse
import sys

IDS = 26
MOTIONS = ["walk_short", "walk_medium", "walk_long", "turn_left", "turn_right", "turn_around",
           "pan", "knock_down", "get_up"]
MOTION_KEYS = {"page", "pages", "deg_per_page", "mm_per_page"}


class Failure(Exception):
    pass


def fail(path, line, message):
    raise Failure(f"{path}:{line}: error: {message}")


def integers(path, line, text, count, low, high, what):
    fields = text.split()
    if len(fields) != count:
        fail(path, line, f"{what}: {count} values expected, {len(fields)} found")
    values = []
    for field in fields:
        try:
            value = int(field)
        except ValueError:
            fail(path, line, f"{what}: '{field}' is not an integer")
        if not low <= value <= high:
            fail(path, line, f"{what}: {value} is outside {low}..{high}")
        values.append(value)
    return values


def seconds_ms(path, line, field, what):
    try:
        value = float(field)
    except ValueError:
        fail(path, line, f"{what}: '{field}' is not a number")
    if not 0.0 <= value <= 65.535:
        fail(path, line, f"{what}: {field} s is outside 0..65.535 s")
    return int(round(value * 1000))


def read_play_param(path, line, text):
    fields = text.split()
    if len(fields) != 5:
        fail(path, line, f"play_param: 5 values expected (next exit repeat speed inertia), {len(fields)} found")
    nxt, ext, repeat = integers(path, line, " ".join(fields[:3]), 3, 0, 255, "play_param")
    if repeat < 1:
        fail(path, line, "play_param: repeat must be at least 1")
    try:
        speed = float(fields[3])
    except ValueError:
        fail(path, line, f"play_param: speed '{fields[3]}' is not a number")
    if not 0.1 <= speed <= 10.0:
        fail(path, line, f"play_param: speed {fields[3]} is outside 0.1..10")
    integers(path, line, fields[4], 1, 0, 255, "play_param inertia")
    return nxt, ext, repeat, int(round(speed * 100))


def read_step(path, line, text):
    fields = text.split()
    if len(fields) != IDS + 2:
        fail(path, line, f"step: {IDS} positions, a pause and a time expected, {len(fields)} values found")
    goals = integers(path, line, " ".join(fields[:IDS]), IDS, 0, 1023, "step position")
    return goals, seconds_ms(path, line, fields[IDS], "step pause"), seconds_ms(path, line, fields[IDS + 1], "step time")


def read_mtn(path):
    """Returns (enabled mask, pages); a page is a dict with its line for the link checks."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError) as e:
        raise Failure(f"{path}: error: cannot read: {e}")
    enabled, pages, page, seen = None, [], None, set()
    for number, raw in enumerate(lines, 1):
        text = raw.strip()
        if not text:
            continue
        if text == "page_begin":
            if page is not None:
                fail(path, number, "page_begin inside a page (page_end missing)")
            page = {"line": number, "name": "", "play": None, "steps": []}
            continue
        if text == "page_end":
            if page is None:
                fail(path, number, "page_end outside a page")
            if page["play"] is None:
                fail(path, number, "a page without play_param")
            pages.append(page)
            if len(pages) > 255:
                fail(path, number, "more than 255 pages")
            page = None
            continue
        key, sep, value = text.partition("=")
        if not sep:
            fail(path, number, f"'{text[:40]}' is neither key=value nor page_begin/page_end")
        if page is None:
            if key in ("type", "version", "motor_type"):
                if key == "type" and value != "motion":
                    fail(path, number, f"type is '{value[:40]}', not motion")
            elif key == "enable":
                bits = integers(path, number, value, IDS, 0, 1, "enable")
                enabled = sum(bit << i for i, bit in enumerate(bits))
            else:
                fail(path, number, f"unknown key '{key[:40]}' outside a page")
            seen.add(key)
            continue
        if key == "name":
            page["name"] = value.strip()
        elif key == "compliance":
            integers(path, number, value, IDS, 0, 7, "compliance")
        elif key == "play_param":
            page["play"] = read_play_param(path, number, value)
        elif key == "step":
            if len(page["steps"]) == 255:
                fail(path, number, "more than 255 steps in a page")
            page["steps"].append(read_step(path, number, value))
        else:
            fail(path, number, f"unknown key '{key[:40]}' in a page")
    if page is not None:
        fail(path, page["line"], "page_begin without page_end")
    if enabled is None:
        fail(path, len(lines) or 1, "no enable= line: which servos to drive is unknown")
    for index, page in enumerate(pages, 1):
        for link, what in ((page["play"][0], "next"), (page["play"][1], "exit")):
            if link > len(pages):
                fail(path, page["line"], f"page {index}'s {what} page {link} does not exist ({len(pages)} pages)")
    return enabled, pages


def page_number(path, line, pages, value):
    if value.isdigit():
        n = int(value)
        if not 1 <= n <= len(pages):
            fail(path, line, f"page {n} does not exist ({len(pages)} pages)")
        return n
    matches = [i for i, p in enumerate(pages, 1) if p["name"] == value]
    if not matches:
        fail(path, line, f"no page is named '{value[:40]}'")
    if len(matches) > 1:
        fail(path, line, f"pages {', '.join(map(str, matches))} are all named '{value[:40]}': give a number")
    return matches[0]


def read_map(path, pages):
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError) as e:
        raise Failure(f"{path}: error: cannot read: {e}")
    motions, pan = {}, 0xFF
    for number, raw in enumerate(lines, 1):
        text = raw.split("#", 1)[0].strip()
        if not text:
            continue
        name, *pairs = text.split()
        if name not in MOTIONS:
            fail(path, number, f"unknown motion '{name[:40]}' (one of {', '.join(MOTIONS)})")
        if name in motions or (name == "pan" and pan != 0xFF):
            fail(path, number, f"{name} is mapped twice")
        values = {}
        for pair in pairs:
            key, sep, value = pair.partition("=")
            allowed = {"servo"} if name == "pan" else MOTION_KEYS
            if not sep or key not in allowed:
                fail(path, number, f"'{pair[:40]}': expected one of {', '.join(sorted(allowed))} as key=value")
            values[key] = value
        if name == "pan":
            if "servo" not in values:
                fail(path, number, "pan needs servo=ID")
            pan = integers(path, number, values["servo"], 1, 0, IDS - 1, "servo")[0]
            continue
        if "page" not in values:
            fail(path, number, f"{name} needs page=")
        page = page_number(path, number, pages, values["page"])
        count = integers(path, number, values.get("pages", "0"), 1, 0, 255, "pages")[0]
        mm = integers(path, number, values.get("mm_per_page", "0"), 1, 0, 10000, "mm_per_page")[0]
        try:
            cdeg = int(round(float(values.get("deg_per_page", "0")) * 100))
        except ValueError:
            fail(path, number, f"deg_per_page '{values['deg_per_page'][:40]}' is not a number")
        if not 0 <= cdeg <= 36000:
            fail(path, number, "deg_per_page is outside 0..360")
        if name.startswith("turn") and cdeg == 0 and count == 0:
            fail(path, number, f"{name} needs deg_per_page= (or pages=)")
        if name.startswith("walk") and count == 0:
            fail(path, number, f"{name} needs pages= (a walking chain loops until asked to stop)")
        motions[name] = (page, count, cdeg, mm)
    return motions, pan


def comment(text):
    """Text safe inside a C comment: letters, digits and a few marks (no */, no trigraphs)."""
    return "".join(ch if ch.isascii() and (ch.isalnum() or ch in " _.-+()") else "_" for ch in text[:30])


def c_source(mtn, map_path, enabled, pages, motions, pan):
    steps, rows = [], ["  {0, 0, 1, 0, 100, 0}, /* page 0: unused */"]
    for index, page in enumerate(pages, 1):
        nxt, ext, repeat, speed = page["play"]
        rows.append(f"  {{{nxt}, {ext}, {repeat}, {len(page['steps'])}, {speed}, {len(steps)}}}, "
                    f"/* {index} {comment(page['name'])} */")
        steps.extend(page["steps"])
    step_rows = [f"  {{{{{', '.join(map(str, g))}}}, {pause}, {time}}}," for g, pause, time in steps]
    if not step_rows:
        step_rows = ["  {{0}, 0, 0}, /* none: C has no empty arrays */"]
    motion_rows = [f"    {{{motions[m][0]}, {motions[m][1]}, {motions[m][2]}, {motions[m][3]}}}, /* {m} */"
                   if m in motions else f"    {{0, 0, 0, 0}}, /* {m}: not mapped */" for m in MOTIONS]
    sources = f"{comment(mtn.rsplit('/', 1)[-1])} and {comment(map_path.rsplit('/', 1)[-1])}"
    return "\n".join([
        f"/* Generated by firmware/tools/mtn-to-c.py from {sources}: do not edit. */",
        '#include "pfnav_motion.h"', "",
        "static const pfm_step steps[] = {", *step_rows, "};", "",
        "static const pfm_page pages[] = {", *rows, "};", "",
        "const pfm_book pfm_stock_book = {",
        f"    pages, {len(pages) + 1}, steps, {len(steps)}, 0x{enabled:07X}u,",
        "    {", *motion_rows, "    },",
        f"    {pan}}};", ""])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mtn", help="the RoboPlus Motion file (.mtn)")
    parser.add_argument("map", help="the motion map: which pages play pfnav's motions")
    parser.add_argument("-o", "--output", required=True, help="the C file to write")
    args = parser.parse_args()
    try:
        enabled, pages = read_mtn(args.mtn)
        motions, pan = read_map(args.map, pages)
        text = c_source(args.mtn, args.map, enabled, pages, motions, pan)
    except Failure as e:
        print(e, file=sys.stderr)
        return 1
    with open(args.output, "w", encoding="utf-8") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
