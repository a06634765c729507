"""tmuxcells.py - what a tmux pane shows, cell by cell: `capture-pane -e`
output parsed into rows of (char, shown fg, shown bg), 24-bit colours as
(r, g, b) and None for the default colour (reverse video applied)."""
import re

SGR = re.compile(r"\033\[([0-9;]*)m")


def parse(text):
    grid = []
    for line in text.split("\n"):
        fg = bg = None
        rev = False
        row = []
        i = 0
        while i < len(line):
            m = SGR.match(line, i)
            if m:
                ps = [int(x) if x else 0 for x in m.group(1).split(";")]
                j = 0
                while j < len(ps):
                    p = ps[j]
                    if p == 0:
                        fg = bg = None
                        rev = False
                    elif p == 7:
                        rev = True
                    elif p == 27:
                        rev = False
                    elif p in (38, 48) and j + 1 < len(ps) and ps[j + 1] == 2:
                        c = tuple(ps[j + 2:j + 5])
                        if p == 38:
                            fg = c
                        else:
                            bg = c
                        j += 4
                    elif p in (38, 48) and j + 1 < len(ps) and ps[j + 1] == 5:
                        j += 2
                    elif p == 39:
                        fg = None
                    elif p == 49:
                        bg = None
                    j += 1
                i = m.end()
                continue
            row.append((line[i], bg if rev else fg, fg if rev else bg))
            i += 1
        grid.append(row)
    return grid


def shown(cell):
    """The colour a uniform cell shows: a space its background, a full block
    its ink; ("mixed", char) for any other symbol."""
    ch, fg, bg = cell
    return bg if ch == " " else fg if ch == "\u2588" else ("mixed", ch)
