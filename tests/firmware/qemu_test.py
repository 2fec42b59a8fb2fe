#!/usr/bin/env python3
"""The robot's firmware in QEMU, driven by the PC over a pseudo-terminal (docs/body-bus.md).

    qemu_test.py PFNAV_BINARY SOURCE_DIR TEST

TEST is one of: missions, watchdog, corruption, restart. Exit 0: passed, 1: failed, 77: skipped
(no qemu-system-arm or arm-none-eabi-gcc). Each test boots its own QEMU with the image built by
scripts/firmware-image, serves the body with `pfnav robot --body-bus`, and runs `pfnav run
--link serial://PTY` against it.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

PFNAV, SOURCE, TEST = sys.argv[1], sys.argv[2], sys.argv[3]
FAST = 25  # simulated seconds per wall second in the mission tests


def die_with_parent():
    """In the child: killed when this script dies (ctest's timeout or a killed run), so that no
    QEMU or body server is left running on the machine."""
    import ctypes
    PR_SET_PDEATHSIG = 1
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


class Rig:
    """QEMU running the firmware, and the body server on its bus."""

    def __init__(self, work):
        self.work = work
        subprocess.run([os.path.join(SOURCE, "scripts/firmware-image"), "qemu", work],
                       check=True, stdout=subprocess.DEVNULL)
        self.qemu_out = open(os.path.join(work, "qemu.out"), "w+")
        self.qemu = subprocess.Popen(
            ["qemu-system-arm", "-M", "stm32vldiscovery", "-nographic", "-monitor", "none",
             "-kernel", os.path.join(work, "robot-qemu.elf"), "-serial", "pty", "-serial", "pty"],
            stdout=self.qemu_out, stderr=subprocess.STDOUT, preexec_fn=die_with_parent)
        ptys = {}
        for _ in range(200):
            self.qemu_out.seek(0)
            ptys = dict(
                (label, path) for path, label in
                re.findall(r"redirected to (/dev/pts/\d+) \(label (serial\d)\)", self.qemu_out.read()))
            if len(ptys) == 2:
                break
            if self.qemu.poll() is not None:
                raise SystemExit("QEMU stopped: " + open(self.qemu_out.name).read())
            time.sleep(0.05)
        self.link, self.bus = "serial://" + ptys["serial0"], "serial://" + ptys["serial1"]
        self.body = None
        self.body_log = None

    def start_body(self, seed, speed, name="body"):
        self.stop_body()
        self.body_log = os.path.join(self.work, f"{name}-{seed}.log")
        self.body = subprocess.Popen(
            [PFNAV, "robot", "--body-bus", self.bus, "--world", "config1", "--seed", str(seed),
             "--speed", str(speed)], stderr=open(self.body_log, "w"), preexec_fn=die_with_parent)

    def stop_body(self):
        if self.body is None:
            return ""
        self.body.send_signal(signal.SIGINT)
        self.body.wait(timeout=30)
        self.body = None
        return open(self.body_log).read()

    def pc(self, seed, speed, *extra):
        return subprocess.Popen(
            [PFNAV, "run", "--link", self.link, "--world", "config1", "--seed", str(seed),
             "--speed", str(speed), "--json", *extra],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=die_with_parent)

    def mission(self, seed, speed=FAST, *extra):
        pc = self.pc(seed, speed, *extra)
        out, err = pc.communicate(timeout=600)
        if pc.returncode not in (0, 3):  # 3: the mission ended without its task done
            raise SystemExit(f"pfnav run failed ({pc.returncode}): {err}")
        return json.loads(out)

    def close(self):
        self.stop_body()
        self.qemu.kill()
        self.qemu.wait()


def firmware_counters(log):
    """The firmware's own counters in the body side's last report."""
    line = [l for l in log.splitlines() if "firmware counters:" in l][-1]
    return {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)", line)}


def check(condition, message):
    if not condition:
        raise SystemExit("FAILED: " + message)
    print("ok:", message)


def test_missions(rig):
    """Whole missions through the firmware succeed as often as over the in-process emulator."""
    seeds = range(1, 21)
    through, inproc = 0, 0
    for s in seeds:
        rig.start_body(s, FAST)
        through += rig.mission(s)["success"]
        rig.stop_body()
        r = subprocess.run([PFNAV, "run", "--link", "inproc", "--world", "config1", "--seed", str(s),
                            "--speed", str(FAST), "--json"], capture_output=True, text=True)
        if r.returncode not in (0, 3):
            raise SystemExit(f"pfnav run --link inproc failed ({r.returncode}): {r.stderr}")
        inproc += json.loads(r.stdout)["success"]
    print(f"config1, seeds 1-20: {through} through the firmware in QEMU, {inproc} over the "
          f"in-process emulator")
    check(through >= 19, f"{through} of 20 missions through the firmware succeed (at least 19)")
    check(through >= inproc - 1, "as many as over the in-process emulator, within one")


def test_watchdog(rig):
    """A PC killed mid-mission: the firmware stops the body within its 500 ms watchdog."""
    rig.start_body(1, 1)
    pc = rig.pc(1, 1)
    time.sleep(6)  # the mission under way, commands going
    check(pc.poll() is None, "the PC is still driving the robot after 6 s")
    pc.kill()
    killed = time.time()
    pc.wait()
    time.sleep(2)
    log = rig.stop_body()
    stops = [float(t) for t in
             re.findall(r"\[(\d+\.\d+)\] the firmware's watchdog stopped the body", log)]
    after = [t - killed for t in stops if t > killed - 0.05]
    print("watchdog stops after the kill (s):", [round(a, 3) for a in after])
    check(len(after) >= 1, "the body side saw the firmware's watchdog stop after the PC died")
    # 500 ms of silence, then at most a sensor period and a bus round trip; a loaded host adds.
    check(after[0] <= 0.5 + 0.4, f"it came {after[0]:.3f} s after the kill (watchdog 0.5 s)")
    check(after[0] >= 0.3, "and not before the watchdog's time")


def test_corruption(rig):
    """Bytes corrupted, cut and duplicated on the line: rejected and counted, never executed."""
    rig.start_body(2, FAST)
    r = rig.mission(2, FAST, "--link-faults", "harsh")
    log = rig.stop_body()
    c = firmware_counters(log)
    print("firmware:", c, "PC:", r["link"]["commands"], "commands; the mission:", r["outcome"])
    check(r["motions"] > 20, "the mission ran over the harsh line")
    check(c["crc_errors"] + c["header_errors"] > 0,
          "the firmware rejected and counted corrupted frames")
    check(c["dropped_bytes"] > 0, "and the bytes around them")
    check(c["commands"] <= r["link"]["commands"],
          "it executed no command the PC did not send (each once)")
    check(c["commands"] >= r["link"]["commands"] - r["link"]["given_up"] - 1,
          "and every command the PC saw acknowledged")


def test_restart(rig):
    """A PC that dies is replaced by a new one, which the robot obeys."""
    rig.start_body(3, FAST)
    pc = rig.pc(3, FAST)
    time.sleep(3)
    pc.kill()
    pc.wait()
    r = rig.mission(3)
    log = rig.stop_body()
    check(r["success"], "the new PC's mission succeeds")
    check(log.count("a new session") >= 2, "the robot opened a session for each PC")


def main():
    if not shutil.which("qemu-system-arm") or not shutil.which("arm-none-eabi-gcc"):
        print("skipped: qemu-system-arm or arm-none-eabi-gcc missing (scripts/setup installs them)")
        return 77
    with tempfile.TemporaryDirectory() as work:
        rig = Rig(work)
        try:
            {"missions": test_missions, "watchdog": test_watchdog, "corruption": test_corruption,
             "restart": test_restart}[TEST](rig)
        finally:
            rig.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
