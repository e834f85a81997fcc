#!/usr/bin/python3
"""Times LinuxCNC's image-to-gcode against `basso mill` on mill_bench's job.

Issue 5, point 7: a 640 x 820 relief, 80 mm wide, 3.175 mm ball, 0.5 mm
stepover, 0.01 mm tolerance. image-to-gcode (/usr/bin/image-to-gcode, Debian
package linuxcnc-uspace) asks for its options in a Tk dialog; `i2g` below
loads the script as a module, replaces that dialog (its `ui` function) by the
fixed options of I2G_OPTIONS and runs its own `main`, so the conversion is
exactly the program's, only without a display.

Sub-commands (run with /usr/bin/python3: it has numpy, PIL and tkinter):
  relief DIR                  write DIR/relief.png (8-bit) and DIR/relief.exr
  i2g PNG OUT.ngc DEPTH_MM [EXPAND]
                              run image-to-gcode on PNG, G-code to OUT.ngc
                              (EXPAND: its border option, default 0 = none)
  compare [--basso BIN] [--dir DIR] [--repeat N] [--i2g-expand 0|1|2]
                              all of it; one JSON line per program on stdout
"""
import importlib.machinery
import importlib.util
import json
import os
import sys

I2G = "/usr/bin/image-to-gcode"
ROWS, COLS, WIDTH_MM = 820, 640, 80.0
PIXEL_MM = WIDTH_MM / COLS
TOOL_MM, STEPOVER_MM, TOLERANCE_MM = 3.175, 0.5, 0.01

# image-to-gcode's option keys (its `ui` dictionary), set to the job. Indices
# are into its option menus: units 1 = G21 (mm); tool_type 0 = ball end;
# pattern 0 = rows (lines along X, stepping in Y); converter 2 = alternating
# (zigzag); bounded 0 = no lace bounding; expand 0 = no border (the tool
# centre stays where the whole tool fits inside the image, as the program's
# default); roughing_offset 0 = no roughing pass. Feed, plunge, spindle and
# safe Z are basso mill's defaults. `depth` is filled in from the relief.
I2G_OPTIONS = dict(
    units=1, invert=False, normalize=False, expand=0,
    tolerance=TOLERANCE_MM, pixel_size=PIXEL_MM,
    feed_rate=1000.0, plunge_feed_rate=300.0, spindle_speed=18000.0,
    pattern=0, converter=2, depth=None,
    pixelstep=int(round(STEPOVER_MM / PIXEL_MM)),  # 0.5 mm = 4 pixels
    tool_diameter=TOOL_MM, safety_height=5.0, tool_type=0,
    bounded=0, contact_angle=45.0, roughing_offset=0.0, roughing_depth=0.0,
)


def relief_heights():
    """mill_bench.cpp's synthetic relief (mm), row 0 at the top of the image
    (cos(31 y) is even, so the relief reads the same with either row order)."""
    import numpy as np
    r = np.arange(ROWS, dtype=np.float64)[:, None]
    c = np.arange(COLS, dtype=np.float64)[None, :]
    x = (c + 0.5) / COLS - 0.5
    y = (r + 0.5) / ROWS - 0.5
    d2 = x * x + y * y
    h = np.maximum(0.0, 3.0 * (1 - 4 * d2)) + 0.4 * np.sin(40 * x) * np.cos(31 * y)
    # mill_bench rounds to float before clamping; so do we
    return np.maximum(np.float32(0), h.astype(np.float32))


def write_exr(path, heights, pixel_mm):
    """A minimal uncompressed scanline OpenEXR (Python has no OpenEXR module
    here): one FLOAT channel Y, heights in mm, and basso's bassoPixelMm."""
    import struct
    rows, cols = heights.shape

    def attribute(name, kind, value):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value

    box = struct.pack("<4i", 0, 0, cols - 1, rows - 1)
    header = b"".join([
        struct.pack("<ii", 20000630, 2),
        attribute("channels", "chlist", b"Y\0" + struct.pack("<iB3xii", 2, 0, 1, 1) + b"\0"),
        attribute("compression", "compression", b"\0"),
        attribute("dataWindow", "box2i", box),
        attribute("displayWindow", "box2i", box),
        attribute("lineOrder", "lineOrder", b"\0"),
        attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0)),
        attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)),
        attribute("screenWindowWidth", "float", struct.pack("<f", 1.0)),
        attribute("bassoPixelMm", "double", struct.pack("<d", pixel_mm)),
        b"\0"])
    line_bytes = 8 + 4 * cols
    first = len(header) + 8 * rows
    with open(path, "wb") as f:
        f.write(header)
        f.write(struct.pack("<%dQ" % rows, *(first + y * line_bytes for y in range(rows))))
        for y in range(rows):
            f.write(struct.pack("<ii", y, 4 * cols) + heights[y].astype("<f4").tobytes())


def write_relief(folder):
    """relief.png: 8-bit, 255 = the highest point, 0 = height 0 (image-to-gcode
    reads 8 bits only: PIL's convert("L") clips a 16-bit PNG at level 255).
    relief.exr: the float32 heights in mm for basso, as mill_bench writes them.
    Returns the relief depth (mm) and the PNG's largest quantization error."""
    import numpy as np
    from PIL import Image
    os.makedirs(folder, exist_ok=True)
    h = relief_heights()
    depth = float(h.max())
    levels = np.rint(h / depth * 255.0).astype(np.uint8)
    Image.fromarray(levels, mode="L").save(os.path.join(folder, "relief.png"))
    write_exr(os.path.join(folder, "relief.exr"), h, PIXEL_MM)
    quant = float(np.abs(levels / 255.0 * depth - h).max())
    return depth, quant


def run_image_to_gcode(png, out, depth, expand=0):
    """image-to-gcode's own main() on `png` with I2G_OPTIONS, output to `out`."""
    sys.argv = [I2G, png]  # its BASE (for rs274 and locale paths) is argv[0]/..
    loader = importlib.machinery.SourceFileLoader("image_to_gcode", I2G)
    spec = importlib.util.spec_from_loader("image_to_gcode", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)  # __name__ is not "__main__": defines, runs nothing
    options = dict(I2G_OPTIONS, depth=depth, expand=expand)
    module.ui = lambda im, nim, name: dict(options)
    import warnings
    warnings.simplefilter("ignore", DeprecationWarning)  # numpy.fromstring
    saved = sys.stdout
    with open(out, "w") as f:
        sys.stdout = f  # its Gcode writer prints every line to sys.stdout
        try:
            module.main()
        finally:
            sys.stdout = saved


def main(argv):
    if len(argv) == 3 and argv[1] == "relief":
        depth, quant = write_relief(argv[2])
        print(json.dumps({"depth_mm": depth, "png_quantization_mm": quant}))
    elif len(argv) in (5, 6) and argv[1] == "i2g":
        run_image_to_gcode(argv[2], argv[3], float(argv[4]), int(argv[5]) if len(argv) > 5 else 0)
    elif len(argv) >= 2 and argv[1] == "compare":
        from image_to_gcode_compare import compare
        compare(argv[2:])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
