"""shots.py - pictures for the tests that look at a real screen (QEMU's
screendump, an X terminal's window): binary PPM read and written, and a
screen polled until it shows what is expected (a screen catches up
asynchronously: a terminal draws after the program wrote, a DRM flush lands
later), so that a slow machine waits longer instead of failing.
"""
import time


def parse_ppm(data, what="PPM"):
    """(w, h, pixels) of a binary 8-bit P6 file's bytes; ValueError otherwise."""
    fields, pos = [], 0
    try:
        while len(fields) < 4:
            while data[pos:pos + 1].isspace():
                pos += 1
            if data[pos:pos + 1] == b"#":
                pos = data.index(b"\n", pos)
                continue
            start = pos
            while pos < len(data) and not data[pos:pos + 1].isspace():
                pos += 1
            if start == pos:
                raise ValueError(f"{what}: header cut short")
            fields.append(data[start:pos])
        if fields[0] != b"P6" or int(fields[3]) != 255:
            raise ValueError(f"{what}: not an 8-bit P6 PPM")
        w, h = int(fields[1]), int(fields[2])
    except (IndexError, ValueError) as e:
        raise ValueError(f"{what}: {e}") from None
    pos += 1
    px = data[pos:pos + w * h * 3]
    if len(px) != w * h * 3:
        raise ValueError(f"{what}: truncated")
    return w, h, px


def read_ppm(path):
    with open(path, "rb") as f:
        return parse_ppm(f.read(), path)


def write_ppm(path, w, h, px):
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h) + bytes(px))


def poll(take, judge, timeout=15, interval=0.25):
    """Calls take() (a picture, or None when none could be taken) and
    judge(picture) -> (ok, message) until ok or timeout seconds have passed.
    Returns (ok, message, last picture)."""
    end = time.monotonic() + timeout
    ok, msg, pic = False, "no picture could be taken", None
    while True:
        got = take()
        if got is not None:
            pic = got
            ok, msg = judge(got)
            if ok:
                return ok, msg, pic
        if time.monotonic() >= end:
            return ok, msg, pic
        time.sleep(interval)


def wait(pred, timeout=30, interval=0.1):
    """True once pred() is true, polled every interval seconds; after
    timeout seconds, pred()'s last answer."""
    end = time.time() + timeout
    while time.time() < end:
        if pred():
            return True
        time.sleep(interval)
    return pred()
