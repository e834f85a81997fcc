"""`image_to_gcode_driver.py compare`: times image-to-gcode and basso mill on
the same relief, checks every program with LinuxCNC's rs274, simulates it
against the relief with `basso simulate` and prints one JSON line per program
(wall seconds best of N, CPU seconds of that run, the load average before the
runs, bytes, lines, rs274's verdict, the lowest Z cut, the XY extent of the
cuts, gouge and leftover)."""
import argparse
import json
import math
import os
import re
import resource
import subprocess
import sys
import time

import image_to_gcode_driver as drv

RS274 = "/usr/bin/rs274"


def run_quietly(command):
    """Runs `command` with its output kept off ours; its stderr if it fails."""
    run = subprocess.run(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        sys.exit("%s failed (exit %d): %s" % (" ".join(command), run.returncode,
                                              run.stderr.strip()))


def timed(command, repeat):
    """(best wall s, CPU s of that run, load average before) over `repeat`
    runs of `command`. CPU counts every thread, so it may exceed wall."""
    best, load = None, load_average()
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        run_quietly(command)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        if best is None or wall < best[0]:
            best = (wall, cpu)
    return best + (load,)


def load_average():
    with open("/proc/loadavg") as f:
        return [float(v) for v in f.read().split()[:3]]


def canon_args(line):
    """'  12 N..... NAME(1.0, 2.0, ...)' -> ('NAME', [1.0, 2.0, ...])."""
    open_at = line.find("(")
    if open_at < 0:
        return (line.split() or [""])[-1], []
    name = line[:open_at].split()[-1]
    args = []
    for token in line[open_at + 1:line.rfind(")")].split(","):
        try:
            args.append(float(token))
        except ValueError:
            pass  # CANON_PLANE_XZ and the like
    return name, args


# Canonical ARC_FEED(first_end, second_end, first_centre, second_centre,
# rotation, axis_end, ...): (first, second, axis) per plane, as x/y/z indices.
PLANE_AXES = {"CANON_PLANE_XY": (0, 1, 2), "CANON_PLANE_YZ": (1, 2, 0),
              "CANON_PLANE_XZ": (2, 0, 1)}


def arc_low_z(plane, start, args):
    """Lowest Z on an arc from `start` (x, y, z): the end points, or the
    circle's bottom when the swept angle passes it."""
    first, second, axis = PLANE_AXES[plane]
    end = [0.0, 0.0, 0.0]
    end[first], end[second], end[axis] = args[0], args[1], args[5]
    low = min(start[2], end[2])
    if axis == 2:
        return low, end  # XY arcs (helices) are linear in Z
    fc, sc, rotation = args[2], args[3], args[4]
    a0, b0 = start[first] - fc, start[second] - sc
    radius = math.hypot(a0, b0)
    t0 = math.atan2(b0, a0)
    t1 = math.atan2(end[second] - sc, end[first] - fc)
    bottom = math.pi if first == 2 else -math.pi / 2  # direction of -Z
    turn = 2 * math.pi
    if rotation > 0:
        sweep, to_bottom = (t1 - t0) % turn, (bottom - t0) % turn
    else:
        sweep, to_bottom = (t0 - t1) % turn, (t0 - bottom) % turn
    sweep += (abs(rotation) - 1) * turn
    if sweep == 0 or to_bottom <= sweep:
        low = min(low, (fc if first == 2 else sc) - radius)
    return low, end


def rs274_check(program, folder):
    """Runs `rs274 -t TOOLS -g program`; its verdict, lowest Z and cut extent."""
    table = os.path.join(folder, "tools.tbl")
    with open(table, "w") as f:
        f.write("".join("T%d P%d Z0 D3.175 ;\n" % (t, t) for t in range(21)))
    run = subprocess.run([RS274, "-t", table, "-g", program], capture_output=True,
                         text=True, stdin=subprocess.DEVNULL)
    errors = [l for l in run.stderr.splitlines() if l.strip() and l.strip() != "executing"]
    pos, plane, low, moves = [0.0, 0.0, 0.0], "CANON_PLANE_XY", math.inf, 0
    box = [math.inf, math.inf, -math.inf, -math.inf]
    for line in run.stdout.splitlines():
        name, args = canon_args(line)
        if name == "SELECT_PLANE":
            plane = line[line.find("(") + 1:line.rfind(")")].strip()
        elif name in ("STRAIGHT_TRAVERSE", "STRAIGHT_FEED", "ARC_FEED", "NURBS_FEED"):
            if name == "ARC_FEED":
                arc_low, end = arc_low_z(plane, pos, args)
            elif name == "NURBS_FEED":
                errors.append("NURBS_FEED: lowest Z taken at its end point only")
                end, arc_low = pos, pos[2]
            else:
                end = args[:3]
                arc_low = min(pos[2], end[2])
            if name != "STRAIGHT_TRAVERSE":
                moves += 1
                low = min(low, arc_low)
                box = [min(box[0], end[0]), min(box[1], end[1]),
                       max(box[2], end[0]), max(box[3], end[1])]
            pos = list(end)
    return {"rs274_exit": run.returncode, "rs274_errors": errors[:5],
            "rs274_ok": run.returncode == 0 and not errors, "feed_moves": moves,
            "min_z_mm": round(low, 4), "cut_xy_mm": [round(v, 4) for v in box]}


def shifted(program, out, dx, dy):
    """A copy of `program` with every X and Y word moved by (dx, dy) mm.
    image-to-gcode writes X = i * pixel, Y = (rows - ts - j) * pixel for the
    tool footprint image[j:j+ts, i:i+ts], whose centre (ts/2 from its first
    sample) is (ts+1)/2 pixels right of and (ts-1)/2 above that point
    (13 and 12 for this job's ts = 25, checked on the vertices); absolute
    moves only, arcs use R or I/K (relative), so a shift puts the program
    in the relief's frame (X0 Y0 at its lower-left corner) for the simulator."""
    word = re.compile(r"([XY])(-?\d+\.?\d*)")
    move = {"X": dx, "Y": dy}
    with open(program) as src, open(out, "w") as dst:
        for line in src:
            dst.write(word.sub(lambda m: "%s%.4f" % (m.group(1), float(m.group(2)) + move[m.group(1)]), line))


def simulate(basso, program, folder, depth):
    """basso simulate against the relief: gouge and leftover statistics (mm)."""
    stem = os.path.splitext(program)[0]
    stock = "%gx%gx%g" % (drv.WIDTH_MM, drv.ROWS * drv.PIXEL_MM, math.ceil(depth) + 1)
    command = [basso, "-q", "simulate", program, "--tool", "ball:%g" % drv.TOOL_MM,
               "--stock", stock, "--target", os.path.join(folder, "relief.exr"),
               "--depth", repr(depth), "--report", stem + ".sim.json", "-o", stem + ".cut.exr"]
    run_quietly(command)
    with open(stem + ".sim.json") as f:
        r = json.load(f)
    d = r["deviation"]
    keep = ("max_gouge_mm", "gouged_cells", "max_leftover_mm", "mean_leftover_mm", "rms_mm",
            "leftover_cells", "cells")
    out = {k: d[k] for k in keep}
    out["feed_time_s"] = r["time"]["feed_s"]
    out["program"] = os.path.basename(program)
    return {"simulated": out}


def file_stats(path):
    with open(path, "rb") as f:
        data = f.read()
    return {"bytes": len(data), "lines": data.count(b"\n")}


def report(program, command, seconds, output, folder, depth, extra):
    wall, cpu, load = seconds
    line = {"program": program, "wall_s": round(wall, 3), "cpu_s": round(cpu, 3),
            "load_avg_before": load}
    line.update(file_stats(output))
    line.update(rs274_check(output, folder))
    line.update({"relief_depth_mm": round(depth, 4), "load_avg_after": load_average(),
                 "command": " ".join(command)})
    line.update(extra)
    print(json.dumps(line), flush=True)


def compare(argv):
    p = argparse.ArgumentParser(prog="image_to_gcode_driver.py compare")
    p.add_argument("--basso", help="basso binary (omit to time image-to-gcode only)")
    p.add_argument("--dir", default="out/compare-image-to-gcode")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--only", choices=["basso", "image-to-gcode"])
    p.add_argument("--i2g-expand", default="0,2",
                   help="image-to-gcode's 'Extend Image Border', one run per value: 0 none "
                        "(its default: the tool centre stays where the whole tool fits in "
                        "the image, leaving (ts+1)/2 pixels uncut along the edges), 1 white, "
                        "2 black (= the relief's floor: the whole relief is cut, the tool "
                        "centre goes half a tool beyond the edges)")
    a = p.parse_args(argv)
    os.makedirs(a.dir, exist_ok=True)
    depth, quant = drv.write_relief(a.dir)
    png, exr = os.path.join(a.dir, "relief.png"), os.path.join(a.dir, "relief.exr")
    for expand in ([] if a.only == "basso" else [int(v) for v in a.i2g_expand.split(",")]):
        name = "image-to-gcode" + ("", " border=white", " border=black")[expand]
        out = os.path.join(a.dir, "image-to-gcode-%d.ngc" % expand)
        command = ["/usr/bin/python3", os.path.abspath(drv.__file__), "i2g", png, out,
                   repr(depth), str(expand)]
        seconds = timed(command, a.repeat)
        extra = {"options": dict(drv.I2G_OPTIONS, depth=depth, expand=expand),
                 "png_quantization_mm": round(quant, 4)}
        if a.basso:
            moved = os.path.join(a.dir, "image-to-gcode-%d.shifted.ngc" % expand)
            ts = int(drv.TOOL_MM / drv.PIXEL_MM + 0.5)  # its tool footprint, pixels
            border = ts if expand else 0  # pixels it adds on every side
            shifted(out, moved, ((ts + 1) / 2 - border) * drv.PIXEL_MM,
                    ((ts - 1) / 2 - border) * drv.PIXEL_MM)
            extra.update(simulate(a.basso, moved, a.dir, depth))
        report(name, command, seconds, out, a.dir, depth, extra)
    if a.basso and a.only != "image-to-gcode":
        out = os.path.join(a.dir, "basso.ngc")
        command = [a.basso, "-q", "mill", exr, "-o", out, "--post", "linuxcnc",
                   "--tool", "ball:3.175", "--stepover", "0.5", "--tolerance", "0.01",
                   "--size-mm", "80"]
        seconds = timed(command, a.repeat)
        extra = {"note": "basso at the time of measuring"}
        extra.update(simulate(a.basso, out, a.dir, depth))
        report("basso mill", command, seconds, out, a.dir, depth, extra)
