#!/usr/bin/env python3
"""Processor-in-the-loop tests: `adrc pil` against `adrc sim` (docs/pil.md).

Usage: pil_test.py <mode> --adrc <adrc> --preset <preset> --image <elf> --qemu-dir <dir> --work <dir>

Modes:
  q15      every family and order in Q15, each with another option of adrc sim
           (limits, noise, feed-forward, manual mode, rate limit, dead time,
           load step): the target's y and u equal adrc sim's to the last bit,
           in the summary (max_abs_y_diff = max_abs_u_diff = 0) and in the CSV
           (the columns k,t,r,y,u[,y_measured] of both, as text).
  float    the same runs in float: |y - y_sim| <= 4e-6 |r| (twice the
           float-against-double bound of docs/controllers.md at h = 1 ms,
           2e-6 |r|: both sides are within it) and |u - u_sim| <= 2e-5
           max|u_sim| (docs/controllers.md states no bound for u; the order-2
           derivative amplifies the FPU's fused multiply-adds, which the host
           build does not contract: 7.6e-6 measured on the M4F).
  faults   --corrupt-every 7 --drop-every 11 gives the same CSV as a clean run
           (target_ticks and target_insn aside: where in a counter period a
           step starts depends on the host's timing), and the summary counts
           the damage and the resends.
  foreign  a set of another library version, of another size, of an unknown
           controller and (Q15, extended precision) for the standard-precision
           controller is refused with its status; the run after it (the set
           in force untouched) is still bit-exact.
  port     --port on QEMU's serial pty (the real-board path), started here:
           the same CSV columns as adrc sim.
  silent   --port on a pseudo-terminal nobody answers: exit status 1 with
           "the link is silent" within the link timeout.
  protocol the image against the protocol of docs/pil.md, spoken by this
           script's own COBS and CRC-16/CCITT-FALSE (not the host's code): a
           step before a set, a bad CRC, an out-of-sequence frame, a wrong
           length and a wrong protocol version get their error frames; a
           resend gets the cached reply, byte for byte; and the steps after
           all that give the commands of a session without them (the
           controller untouched).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

DESIGN = ["--tsettle", "0.5", "--g", "10", "--b0", "1", "--h", "0.001", "--K", "1", "--T", "0.5", "--r", "1"]
DURATION = ["--duration", "0.3"]
# (controller, order, extra options): every family and order, each with one more feature.
SCENARIOS = [
    ("adrc", 1, ["--umin", "-3", "--umax", "3", "--noise", "0.01", "--seed", "3"]),
    ("adrc", 2, ["--delay", "0.002", "--load-step", "0.15,0.5"]),
    ("pidf", 1, ["--u-ff", "0.2"]),
    ("pidf", 2, ["--manual-until", "0.05,0.3"]),
    ("pidf-exact", 1, ["--rate", "40", "--umin", "-5", "--umax", "5"]),
    ("pidf-exact", 2, ["--D", "0.7"]),
]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(cmd, expect=0, timeout=120):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if r.returncode != expect:
        print(" ".join(cmd))
        print(r.stdout[-2000:], r.stderr[-2000:])
        raise SystemExit(f"exit status {r.returncode}, expected {expect}")
    return r


def scenario_args(controller, order, extra, arith):
    return ["--order", str(order), "--plant-order", str(order), "--controller", controller, "--arith", arith,
            *DESIGN, *DURATION, *extra]


def sim_csv(a, args, path):
    run([a.adrc, "sim", *args, "-o", path])
    return read_csv(path)


def pil(a, args, csv, target=True, more=()):
    where = ["--target", a.preset, "--image", a.image, "--qemu-dir", a.qemu_dir] if target else []
    r = run([a.adrc, "pil", *where, *args, *more, "-o", csv, "--json"])
    return json.loads(r.stdout)


def read_csv(path):
    with open(path) as f:
        return [line.rstrip("\n").split(",") for line in f]


def sim_columns(rows, n):
    return [",".join(row[:n]) for row in rows]


def compare_csv(pil_rows, sim_rows, what):
    n = len(sim_rows[0])
    check(pil_rows[0][:n] == sim_rows[0] and pil_rows[0][n:] == ["target_ticks", "target_insn", "target_flags"],
          f"{what}: CSV header is adrc sim's plus target_ticks,target_insn,target_flags")
    same = sim_columns(pil_rows, n) == sim_columns(sim_rows, n)
    if not same:
        for k, (p, s) in enumerate(zip(pil_rows, sim_rows)):
            if p[:n] != s:
                print(f"  first difference at row {k}: pil {p[:n]} sim {s}")
                break
    check(same, f"{what}: the CSV columns {','.join(sim_rows[0])} equal adrc sim's ({len(sim_rows) - 1} ticks)")


def mode_q15(a):
    for controller, order, extra in SCENARIOS:
        what = f"{a.preset} q15 {controller} order {order} {' '.join(extra)}"
        args = scenario_args(controller, order, extra, "q15")
        base = os.path.join(a.work, f"q15_{controller}_{order}")
        s = pil(a, args, base + "_pil.csv")
        check(s["max_abs_y_diff"] == 0 and s["max_abs_u_diff"] == 0,
              f"{what}: max_abs_y_diff {s['max_abs_y_diff']} max_abs_u_diff {s['max_abs_u_diff']} (0 expected), "
              f"{s['insn_per_step_mean']} insn/step")
        check(s["core"] == a.preset and s["ticks"] == 301, f"{what}: core {s['core']}, {s['ticks']} ticks")
        compare_csv(read_csv(base + "_pil.csv"), sim_csv(a, args, base + "_sim.csv"), what)
        if "--manual-until" in extra:
            check(s["steps_manual"] == 50, f"{what}: the manual flag on the first 50 steps ({s['steps_manual']})")
        if "--umax" in extra:
            check(s["steps_limited"] > 0, f"{what}: the limited flag reported ({s['steps_limited']} steps)")


def mode_float(a):
    for controller, order, extra in SCENARIOS:
        what = f"{a.preset} float {controller} order {order} {' '.join(extra)}"
        args = scenario_args(controller, order, extra, "float")
        base = os.path.join(a.work, f"float_{controller}_{order}")
        s = pil(a, args, base + "_pil.csv")
        rows = sim_csv(a, args, base + "_sim.csv")
        u_peak = max(abs(float(row[4])) for row in rows[1:])
        check(s["max_abs_y_diff"] <= 4e-6 * 1.0 and s["max_abs_u_diff"] <= 2e-5 * u_peak,
              f"{what}: max_abs_y_diff {s['max_abs_y_diff']:.3g} <= 4e-6, max_abs_u_diff "
              f"{s['max_abs_u_diff']:.3g} <= 2e-5 x {u_peak:.3g}; {s['insn_per_step_mean']} insn/step")
        # The summary's differences are those of the CSVs.
        pil_rows = read_csv(base + "_pil.csv")
        dy = max(abs(float(p[3]) - float(q[3])) for p, q in zip(pil_rows[1:], rows[1:]))
        check(dy == s["max_abs_y_diff"], f"{what}: the summary's max_abs_y_diff is that of the CSVs ({dy:.3g})")


def mode_faults(a):
    controller, order, extra = SCENARIOS[1]
    args = scenario_args(controller, order, extra, "q15")
    clean = pil(a, args, os.path.join(a.work, "clean.csv"))
    damaged = pil(a, args, os.path.join(a.work, "damaged.csv"), more=["--corrupt-every", "7", "--drop-every", "11"])
    # Every column but the step's cost: a count of SysTick (62.5 instructions
    # on the micro:bit) is read at a phase that depends on how long the image
    # polled its UART before the request, which is the host's timing.
    clean_rows = read_csv(os.path.join(a.work, "clean.csv"))
    damaged_rows = read_csv(os.path.join(a.work, "damaged.csv"))
    skip = {clean_rows[0].index("target_ticks"), clean_rows[0].index("target_insn")}
    strip = lambda rows: [[c for i, c in enumerate(row) if i not in skip] for row in rows]
    check(strip(clean_rows) == strip(damaged_rows),
          f"{a.preset}: --corrupt-every 7 --drop-every 11 gives the same CSV (all columns but the step's cost: "
          f"{len(clean_rows) - 1} ticks)")
    check(clean["corrupted"] == 0 and clean["dropped"] == 0, f"{a.preset}: a clean run damages nothing")
    # Over about 2 x 302 frames: every 7th corrupted, every 11th (not 7th) dropped.
    check(damaged["corrupted"] >= 80 and damaged["dropped"] >= 45,
          f"{a.preset}: {damaged['corrupted']} frames corrupted, {damaged['dropped']} dropped")
    # Bounds that hold whatever the host's timing (a busy machine adds
    # resends of its own: a reply later than the resend timeout). A CRC error
    # is a corrupted frame, here or on the target (a corrupted frame whose
    # request or answer was dropped is not seen as one), or a resend on
    # timeout that reached the image cut, while its polled receive was still
    # busy with the request before: at most one per timeout. Every damaged
    # frame costs a resend, and one resend covers at most a request and its
    # answer.
    c, d = damaged["corrupted"], damaged["dropped"]
    check(c / 2 <= damaged["crc_errors"] <= c + damaged["timeouts"],
          f"{a.preset}: the corrupted frames are CRC errors, here or on the target ({damaged['crc_errors']} of {c})")
    check(damaged["frames_resent"] >= (c + d) / 2 and damaged["timeouts"] >= 1,
          f"{a.preset}: the damaged frames resent ({damaged['frames_resent']} resends, {damaged['timeouts']} timeouts)")
    check(damaged["max_abs_y_diff"] == 0 and damaged["max_abs_u_diff"] == 0, f"{a.preset}: still bit-exact")


def mode_foreign(a):
    cases = [("version", "foreign-version", None), ("size", "foreign-size", None),
             ("controller", "unknown-controller", None)]
    args = scenario_args("adrc", 2, [], "q15")
    for defect, result, _ in cases:
        s = pil(a, args, os.path.join(a.work, f"foreign_{defect}.csv"), more=["--foreign", defect])
        f = s["foreign_set"]
        check(f["result"] == result and f["refused_as_expected"],
              f"{a.preset}: a set with the wrong {defect} is refused: {f['result']}")
        check(s["max_abs_y_diff"] == 0 and s["max_abs_u_diff"] == 0,
              f"{a.preset}: after the refused {defect} set the run is bit-exact (the set in force untouched)")
    # h = 20 us, order 2: the Q15 ADRC needs the extended precision; sent for
    # the standard-precision controller, configure() refuses it.
    fast = ["--order", "2", "--plant-order", "2", "--controller", "adrc", "--arith", "q15", "--tsettle", "0.5", "--g",
            "10", "--b0", "1", "--h", "2e-5", "--K", "1", "--T", "0.5", "--r", "1", "--duration", "0.002"]
    s = pil(a, fast, os.path.join(a.work, "foreign_precision.csv"), more=["--foreign", "precision"])
    f = s["foreign_set"]
    check(s["arith"] == "q15-extended" and f["result"] == "refused" and
          f["adrc_status"] == "Q15 set needs the extended precision (Q15Adrc<N, Q15Precision::kExtended>)"
          or (f["result"] == "refused" and "extended" in f["adrc_status"]),
          f"{a.preset}: an extended-precision set for the standard controller: {f['result']} ({f.get('adrc_status')})")
    check(s["max_abs_y_diff"] == 0 and s["max_abs_u_diff"] == 0, f"{a.preset}: the extended-precision run is bit-exact")


def mode_port(a):
    qemu_bin = "qemu-system-riscv32" if a.preset == "rv32" else "qemu-system-arm"
    machine = {"m4f": ["netduinoplus2"], "m0plus": ["microbit"], "m3": ["mps2-an385"], "m7": ["mps2-an500"],
               "m33": ["mps2-an505"], "rv32": ["virt", "-bios", "none"]}[a.preset]
    cmd = [os.path.join(a.qemu_dir, qemu_bin), "-M", *machine, "-nographic", "-monitor", "none", "-serial", "pty",
           "-icount", "shift=0,sleep=off", "-kernel", a.image]
    q = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = q.stdout.readline()
        m = re.search(r"char device redirected to (/dev/\S+)", line)
        check(m is not None, f"{a.preset}: QEMU serial on a pty ({line.strip()})")
        if m is None:
            return
        controller, order, extra = SCENARIOS[0]
        args = scenario_args(controller, order, extra, "q15")
        s = pil(a, args, os.path.join(a.work, "port.csv"), target=False, more=["--port", m.group(1), "--baud", "115200"])
        # A board's DWT or SysTick counts cycles: no instructions, except RISC-V's minstret.
        insn_ok = (s["insn_per_step_mean"] is None) == (a.preset != "rv32")
        check(s["max_abs_y_diff"] == 0 and s["max_abs_u_diff"] == 0 and insn_ok,
              f"{a.preset}: --port {m.group(1)}: bit-exact; {s['ticks_per_step_mean']} {s['counter']} ticks per step, "
              f"instructions {s['insn_per_step_mean']}")
        compare_csv(read_csv(os.path.join(a.work, "port.csv")), sim_csv(a, args, os.path.join(a.work, "port_sim.csv")),
                    f"{a.preset} --port")
    finally:
        q.terminate()
        q.wait(timeout=10)


def mode_silent(a):
    master, slave = os.openpty()
    name = os.ttyname(slave)
    args = scenario_args("adrc", 1, [], "q15")
    start = time.monotonic()
    r = run([a.adrc, "pil", "--port", name, *args, "--link-timeout", "1", "--json"], expect=1)
    took = time.monotonic() - start
    check("the link is silent" in r.stderr and took < 10, f"silent link: exit 1 after {took:.1f} s: {r.stderr.strip()}")
    os.close(master)
    os.close(slave)


def crc16_ccitt_false(data):
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def cobs_encode(data):
    out, block = bytearray(), bytearray()
    for b in data:
        if b == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(b)
            if len(block) == 254:
                out += bytes([255]) + block
                block = bytearray()
    return bytes(out + bytes([len(block) + 1]) + block + b"\x00")


def cobs_decode(data):
    out, i = bytearray(), 0
    while i < len(data):
        code = data[i]
        out += data[i + 1:i + code]
        i += code
        if code != 255 and i < len(data):
            out.append(0)
    return bytes(out)


def frame(seq, ftype, payload=b"", version=1, crc_xor=0):
    body = bytes([version, seq & 0xFF, ftype]) + payload
    crc = crc16_ccitt_false(body) ^ crc_xor
    return cobs_encode(body + bytes([crc & 0xFF, crc >> 8]))


class Session:
    def __init__(self, fd):
        self.fd, self.buffer = fd, bytearray()

    def ask(self, raw, timeout=5.0):
        """Sends raw and returns the first reply with raw's sequence number
        (skipping the answers to the repeated hellos of the start)."""
        os.write(self.fd, raw)
        seq = cobs_decode(raw[:-1])[1] if raw else None
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if 0 in self.buffer:
                cut = self.buffer.index(0)
                block, self.buffer = bytes(self.buffer[:cut]), self.buffer[cut + 1:]
                decoded = cobs_decode(block)
                check(crc16_ccitt_false(decoded[:-2]) == decoded[-2] | (decoded[-1] << 8), "a reply's CRC holds")
                if seq is None or decoded[1] == seq:
                    return decoded
                continue
            import select
            if select.select([self.fd], [], [], 0.05)[0]:
                self.buffer += os.read(self.fd, 256)
        raise SystemExit("no reply from the image")


def step_payload(r, y):
    import struct
    return struct.pack("<iiiiB", r, y, 0, 0, 0)


def mode_protocol(a):
    import struct
    import termios
    import tty
    set_file = os.path.join(a.work, "set.bin")
    run([a.adrc, "pil", "--set-out", set_file, *scenario_args("adrc", 2, [], "q15")])
    set_payload = open(set_file, "rb").read()

    def start_qemu():
        qemu_bin = "qemu-system-riscv32" if a.preset == "rv32" else "qemu-system-arm"
        machine = {"m4f": ["netduinoplus2"], "m0plus": ["microbit"], "m3": ["mps2-an385"], "m7": ["mps2-an500"],
                   "m33": ["mps2-an505"], "rv32": ["virt", "-bios", "none"]}[a.preset]
        q = subprocess.Popen([os.path.join(a.qemu_dir, qemu_bin), "-M", *machine, "-nographic", "-monitor", "none",
                              "-serial", "pty", "-icount", "shift=0,sleep=off", "-kernel", a.image],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        pty = re.search(r"char device redirected to (/dev/\S+)", q.stdout.readline()).group(1)
        fd = os.open(pty, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(fd)
        termios.tcflush(fd, termios.TCIOFLUSH)
        return q, fd

    def hello(sess, seq):
        # QEMU connects its pty within a second, and bytes that reach the
        # UART before the image set it up are lost (the image answers the
        # rest of that frame with a CRC error frame): hello until a hello reply.
        import select
        for _ in range(40):
            os.write(sess.fd, frame(seq, 0x01))
            while select.select([sess.fd], [], [], 0.1)[0]:
                reply = sess.ask(b"")
                if reply[2] == 0x81:
                    return reply
        raise SystemExit("the image never answered hello")

    steps = [(8000, 0), (8000, 500), (8000, 1200), (8000, 2000)]
    # Reference session: hello, set, the steps.
    q, fd = start_qemu()
    try:
        sess = Session(fd)
        h = hello(sess, 40)
        check(h[2] == 0x81 and h[1] == 40, f"{a.preset}: hello answered with its sequence number")
        st = sess.ask(frame(41, 0x02, set_payload))
        check(st[2] == 0x82 and st[3] == 0, f"{a.preset}: the set installed (status {st[3:7].hex()})")
        reference = [sess.ask(frame(42 + i, 0x03, step_payload(*s)))[3:7] for i, s in enumerate(steps)]
    finally:
        q.terminate()
        q.wait(timeout=10)
    q, fd = start_qemu()
    try:
        sess = Session(fd)
        hello(sess, 250)
        r = sess.ask(frame(251, 0x03, step_payload(*steps[0])))
        check(r[2] == 0xFF and r[3] == 4 and r[4] == 251, f"{a.preset}: a step before a set: error no-set, next 251")
        st = sess.ask(frame(251, 0x02, set_payload))
        check(st[2] == 0x82 and st[3] == 0, f"{a.preset}: the set installed")
        first = sess.ask(frame(252, 0x03, step_payload(*steps[0])))
        got = [first[3:7]]
        r = sess.ask(frame(253, 0x03, step_payload(30000, 30000), crc_xor=0x0100))
        check(r[2] == 0xFF and r[3] == 1, f"{a.preset}: a bad CRC: error crc")
        r = sess.ask(frame(7, 0x03, step_payload(30000, 30000)))
        check(r[2] == 0xFF and r[3] == 2 and r[4] == 253, f"{a.preset}: out of sequence: error sequence, next 253")
        r = sess.ask(frame(253, 0x03, step_payload(30000, 30000)[:-1]))
        check(r[2] == 0xFF and r[3] == 3, f"{a.preset}: a step of the wrong length: error malformed")
        r = sess.ask(frame(253, 0x03, step_payload(30000, 30000), version=2))
        check(r[2] == 0xFF and r[3] == 3, f"{a.preset}: another protocol version: error malformed")
        again = sess.ask(frame(252, 0x03, step_payload(30000, 30000)))
        check(again == first, f"{a.preset}: a resend gets the cached reply, byte for byte (the step not run again)")
        got += [sess.ask(frame(253 + i, 0x03, step_payload(*s)))[3:7] for i, s in enumerate(steps[1:])]
        check(got == reference, f"{a.preset}: the commands after the rejected frames equal the clean session's "
                                f"({[struct.unpack('<i', u)[0] for u in got]})")
        check(sess.ask(frame(0, 0x03, step_payload(*steps[0])))[2] == 0x83,
              f"{a.preset}: the sequence number wraps from 255 to 0")
    finally:
        q.terminate()
        q.wait(timeout=10)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("mode", choices=["q15", "float", "faults", "foreign", "port", "silent", "protocol"])
    p.add_argument("--adrc", required=True)
    p.add_argument("--preset", default="")
    p.add_argument("--image", default="")
    p.add_argument("--qemu-dir", default="/usr/bin")
    p.add_argument("--work", required=True)
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    start = time.monotonic()
    globals()["mode_" + a.mode](a)
    print(f"{a.mode}: {len(failures)} failed, {time.monotonic() - start:.1f} s")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
