"""conio_check.py - run.py's side of the conio test (guest.sh conio, the
scene of conioscene.c): the console's cells read back from /dev/vcsa1 after
each phase, compared cell by cell (character and attribute) and with the
cursor, with what Turbo C shows (conio-expect.txt, by hand) and with the same
scene's cells on the memory backend's text layer; the graphics phase's
screen compared with the memory backend's picture of the scene; the cursor
shape each phase asks for, looked at in the screendump.
"""
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
# typed when the scene asks: getche, cgets (7 keys, 5 kept), cscanf
KEYS = ["g"] + list("barebgi") + ["ret", "1", "2", "spc", "3", "4", "ret"]
INPUT = "gbarebgi\r12 34\r"  # the same keys for the memory backend (BGI_INPUT)
# the cursor each phase leaves (conioscene.c): _SOLIDCURSOR, then
# _NORMALCURSOR, hidden after closegraph; the graphics phase is the VT's
# text from before (the text phase's)
CURSOR = {"text": "solid", "graphics": None, "crt": "normal", "closed": "none"}


def load_expect(path=os.path.join(HERE, "conio-expect.txt")):
    """(cells [(char, attr)] by row, cursor (x, y)) of conio-expect.txt."""
    legend, cursor, rows = {}, None, []
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("#") or not line:
                continue
            if line.startswith("attrs "):
                w = line.split()[1:]
                legend = {w[i]: int(w[i + 1], 16) for i in range(0, len(w), 2)}
            elif line.startswith("cursor "):
                cursor = tuple(int(v) for v in line.split()[1:3])
            else:
                rows.append(line[1:-1])
    chars, attrs = rows[:25], rows[25:50]
    cells = [[(ord(c), legend[a]) for c, a in zip(cr, ar)] for cr, ar in zip(chars, attrs)]
    return cells, cursor


def parse_row(hexs):
    b = bytes.fromhex(hexs)
    return [(b[i], b[i + 1]) for i in range(0, len(b), 2)]


def diff(got, want, what):
    """'' when equal, else where they differ. A blank's foreground
    intensity is not compared (a VT's erase keeps the colour, not its
    intensity; nothing of a blank's foreground shows)."""
    bad = []
    for y, (grow, wrow) in enumerate(zip(got, want)):
        for x, ((gc, ga), (wc, wa)) in enumerate(zip(grow, wrow)):
            mask = 0xf7 if wc == 32 and gc == 32 else 0xff
            if gc != wc or (ga & mask) != (wa & mask):
                bad.append(f"({x + 1},{y + 1}) {chr(gc)!r}/{ga:02x} want {chr(wc)!r}/{wa:02x}")
    if not bad:
        return ""
    return f"{len(bad)} cells differ from {what}: " + "; ".join(bad[:6])


class Conio:
    def __init__(self, out, run_probe, result, vm, screen_until, fmt):
        self.out, self.run_probe, self.result, self.vm = out, run_probe, result, vm
        self.screen_until, self.fmt = screen_until, fmt
        self.rows = {}
        self.memory = None
        self.expect = load_expect()
        self.shot = {}

    def memory_cells(self):
        """The scene on the memory backend's text layer: its cells and picture."""
        if self.memory is None:
            ppm = os.path.join(self.out, "expect-conio-graphics.ppm")
            p = subprocess.run(self.run_probe + ["conio-memory"], stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, text=True,
                               env=dict(os.environ, BGI_BACKEND="memory", BGI_TEXTLAYER="1",
                                        BGI_INPUT=INPUT, BGI_SNAPSHOT=ppm))
            cells, cursor = [], None
            for line in p.stdout.splitlines():
                w = line.split()
                if w and w[0] == "@@CELLS":
                    cells.append(parse_row(w[2]))
                elif w and w[0] == "@@CURSOR":
                    cursor = (int(w[1]), int(w[2]))
            self.memory = (cells, cursor, ppm)
        return self.memory

    def line(self, words, be):
        """One serial line of the conio test; True when it was one."""
        tag = words[0]
        if tag == "@@VROW":
            self.rows.setdefault(words[1], {})[int(words[2])] = parse_row(words[3])
        elif tag == "@@VCSA":
            self.vcsa(words[1], int(words[4]), int(words[5]), be)
        elif tag == "@@CONIO":
            phase, wx, wy = words[1], words[2], words[3]
            self.result((wx, wy) == ("73", "25"), f"conio-{be}-{phase}-where",
                        f"wherex/wherey {wx},{wy}, want 73,25")
            path = os.path.join(self.out, f"conio-{be}-{phase}.ppm")
            if phase == "graphics":
                _, _, ppm = self.memory_cells()
                ok, msg = self.screen_until(self.vm, path, lambda size: ppm, self.fmt, 15)
                self.result(ok, f"screen-conio-{be}-graphics", msg)
            else:
                self.shot[phase] = path if self.vm.screendump(path) else None
        else:
            return False
        return True

    def vcsa(self, phase, x, y, be):
        rows = self.rows.get(phase, {})
        got = [rows[r] for r in range(25) if r in rows]
        if len(got) != 25:
            self.result(False, f"conio-{be}-{phase}-vcsa", f"{len(got)} rows read back")
            return
        want, cursor = self.expect
        why = diff(got, want, "Turbo C's")
        self.result(not why, f"conio-{be}-{phase}-turboc", why or "80x25 cells as Turbo C's")
        mcells, mcursor, _ = self.memory_cells()
        why = diff(got, mcells, "the memory backend's text layer") if len(mcells) == 25 else \
            "no cells from the memory backend"
        self.result(not why, f"conio-{be}-{phase}-memory", why or "80x25 cells as the memory backend's")
        self.result((x, y) == cursor == mcursor, f"conio-{be}-{phase}-cursor",
                    f"vcsa cursor {x},{y}; Turbo C {cursor}; memory {mcursor}")
        self.cursor_shape(phase, x, y, be)

    def cursor_shape(self, phase, x, y, be):
        """The VT's cursor in the phase's screendump (fbcon draws it, not
        blinking: guest.sh turns its blink off): the rows of the cursor's
        blank cell that are not the background."""
        want = CURSOR.get(phase)
        path = self.shot.get(phase)
        if want is None:
            return
        if not path:
            self.result(False, f"conio-{be}-{phase}-cursortype", "no screendump")
            return
        import shots
        w, h, px = shots.read_ppm(path)
        cw, ch = 8, 16  # fbcon's 8x16 font on the 1280x960 screen: 160x60
        lit = 0
        bg = px[((y * ch) * w + x * cw) * 3:((y * ch) * w + x * cw) * 3 + 3]
        rows_lit = []
        for r in range(ch):
            o = ((y * ch + r) * w + x * cw) * 3
            cells = [px[o + 3 * i:o + 3 * i + 3] for i in range(cw)]
            if all(c != b"\0\0\0" for c in cells):
                lit += 1
                rows_lit.append(r)
        shape = "solid" if lit >= ch - 2 else "normal" if 1 <= lit <= 3 else "none" if lit == 0 else f"{lit} rows"
        self.result(shape == want, f"conio-{be}-{phase}-cursortype",
                    f"{lit} of {ch} rows lit ({rows_lit}), want {want}; top-left {bg.hex()}")
