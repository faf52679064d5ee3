#!/usr/bin/python3
"""Bad decks are refused by both `blastsph check DECK` and `blastsph run DECK -o OUT`:
exit status exactly 2, exactly one line on stderr reading
`blastsph: error: FILE:LINE:COL: key 'KEY': MESSAGE` with LINE the line of the
offending key (of the table header when the key is missing), the key path
named, and nothing written: the output folder OUT is not created.

    /usr/bin/python3 tests/cases/test_deck_errors.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402

ERROR_RE = re.compile(r"^blastsph: error: (?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?P<rest>.*)$")


DIRECTORY = object()   # the deck path is a folder
UNREADABLE = object()  # the deck file exists without read permission


def case(name, deck, line, key, contains=(), col=None):
    """A bad deck: `deck` text (None: the deck file does not exist), the expected
    error line, key path (None when the error has no key) and message parts."""
    return {"name": name, "deck": deck, "line": line, "key": key, "contains": tuple(contains), "col": col}


TNT_DECK = """units = "SI"
geometry = "1d"
[domain]
min = [-0.01]
max = [0.02]
[[materials]]
name = "tnt"
material = "tnt"
[[shapes]]
type = "box"
material = "tnt"
min = [0.0]
max = [0.01]
spacing = 1.0e-3
density = 1630.0
[[detonators]]
type = "point"
position = [0.0]
[numerics]
t_end = 1.0e-7
"""

STEEL_DECK = """units = "SI"
geometry = "1d"
[domain]
min = [-0.01]
max = [0.02]
[[materials]]
name = "steel"
material = "steel_4340"
[[shapes]]
type = "box"
material = "steel"
min = [0.0]
max = [0.01]
spacing = 1.0e-3
density = 7830.0
internal_energy = 0.0
[numerics]
t_end = 1.0e-7
"""

ARC_DECK = """units = "SI"
geometry = "2d"
[domain]
min = [-1.0, -1.0]
max = [1.0, 1.0]
[[materials]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
[[shapes]]
type = "box"
material = "gas"
min = [-1.0, -1.0]
max = [1.0, 1.0]
spacing = 0.1
density = 1.0
pressure = 1.0
[[gauge_arcs]]
center = [0.0, 0.0]
radius = 0.5
step_deg = {step}
[numerics]
t_end = 0.02
"""


def build_cases():
    base = lib.sod_deck()
    cases = []

    # --- unknown keys (with a did-you-mean)
    d = lib.replace_once(base, "t_end = 0.02", "t_ned = 0.02")
    cases.append(case("misspelt required key t_ned", d, lib.line_of(d, r"^t_ned"), "numerics.t_ned",
                      ["unknown key", "did you mean 't_end'"], col=1))
    d = lib.sod_deck(numerics_extra="clf = 0.3")
    cases.append(case("misspelt optional key clf", d, lib.line_of(d, r"^clf"), "numerics.clf",
                      ["unknown key", "did you mean 'cfl'"], col=1))
    d = lib.replace_once(base, "spacing = 0.08", "spacing = 0.08\ndensty = 0.125", 1)
    cases.append(case("unknown key in a shape", d, lib.line_of(d, r"^densty"), "shapes[1].densty",
                      ["unknown key", "did you mean 'density'"], col=1))

    # --- wrong type
    d = lib.replace_once(base, "density = 1.0", 'density = "abc"')
    cases.append(case("string for a number", d, lib.line_of(d, r'^density = "abc"'), "shapes[0].density",
                      ["expected a number", "string"], col=len("density = ") + 1))

    # --- missing required values (reported at the table that lacks them)
    d = lib.replace_once(base, "t_end = 0.02\n", "")
    cases.append(case("no t_end", d, lib.line_of(d, r"^\[numerics\]"), "numerics.t_end",
                      ["required key is missing"]))
    d = lib.replace_once(base, "spacing = 0.01\n", "")
    cases.append(case("shape without spacing", d, lib.line_of(d, r"^\[\[shapes\]\]", 1), "shapes[0].spacing",
                      ["required key is missing"]))

    # --- unphysical values
    d = lib.replace_once(base, "density = 1.0", "density = -1.0")
    cases.append(case("negative density", d, lib.line_of(d, r"^density = -1.0"), "shapes[0].density",
                      ["must be > 0", "-1"]))
    d = lib.replace_once(base, "spacing = 0.08", "spacing = 0.0")
    cases.append(case("zero spacing", d, lib.line_of(d, r"^spacing = 0.0$"), "shapes[1].spacing",
                      ["must be > 0"]))
    d = lib.replace_once(base, "gamma = 1.4", "gamma = 1.0")
    cases.append(case("gamma = 1", d, lib.line_of(d, r"^gamma"), "materials[0].gamma", ["must be > 1", "got 1"]))
    d = lib.replace_once(base, "gamma = 1.4", "gamma = 0.5")
    cases.append(case("gamma < 1", d, lib.line_of(d, r"^gamma"), "materials[0].gamma",
                      ["must be > 1", "got 0.5"]))
    d = lib.replace_once(base, "pressure = 0.1", "pressure = -0.1")
    cases.append(case("negative pressure of an ideal gas", d, lib.line_of(d, r"^pressure = -0.1"),
                      "shapes[1].pressure", ["must be >= 0"]))

    # --- shapes outside the domain (located at the side that is outside)
    d = lib.replace_once(base, "max = [1.0]", "max = [2.0]")
    cases.append(case("box beyond domain max", d, lib.line_of(d, r"^max = \[2.0\]"), "shapes[1].max",
                      ["outside the [domain]"]))
    d = lib.replace_once(base, "min = [-1.0]", "min = [-1.6]")
    cases.append(case("box below domain min", d, lib.line_of(d, r"^min = \[-1.6\]"), "shapes[0].min",
                      ["outside the [domain]"]))

    # --- TOML syntax error (no key: FILE:LINE:COL: description)
    d = lib.replace_once(base, "t_end = 0.02", "t_end = = 0.02")
    cases.append(case("TOML syntax error", d, lib.line_of(d, r"^t_end = ="), None, []))

    # --- a shape referencing an unknown material
    d = lib.replace_once(base, 'material = "gas"', 'material = "air"', 2)
    cases.append(case("unknown material name", d, lib.line_of(d, r'^material = "air"'), "shapes[1].material",
                      ["'air'"]))

    # --- explosive burn keys
    d = TNT_DECK.replace('material = "tnt"\n', 'material = "tnt"\nlighting_factor = 1.5\n', 1)
    cases.append(case("lighting_factor above 1", d, lib.line_of(d, r"^lighting_factor"), "materials[0].lighting_factor",
                      ["must be", "1.5"]))
    d = TNT_DECK.replace('material = "tnt"\n', 'material = "tnt"\nlighting_factor = 0.0\n', 1)
    cases.append(case("lighting_factor zero", d, lib.line_of(d, r"^lighting_factor"), "materials[0].lighting_factor",
                      ["must be", "0"]))

    # --- strength of solids (docs/deck.md 4.3)
    d = lib.replace_once(base, "gamma = 1.4", "gamma = 1.4\nG = 1.0e9")
    cases.append(case("shear modulus of a fluid", d, lib.line_of(d, r"^G = "), "materials[0].G",
                      ["only used by a material with strength"]))
    d = STEEL_DECK.replace('material = "steel_4340"\n', 'material = "steel_4340"\nstrength = "perfectly_plastic"\n', 1)
    cases.append(case("perfectly_plastic without yield_stress", d, lib.line_of(d, r"^\[\[materials\]\]"),
                      "materials[0].yield_stress", ["required key is missing"]))
    d = STEEL_DECK.replace('material = "steel_4340"\n',
                           'material = "steel_4340"\nstrength = "perfectly_plastic"\nyield_stress = 1e9\njc_C = 0.1\n', 1)
    cases.append(case("Johnson-Cook key with perfectly_plastic", d, lib.line_of(d, r"^jc_C"), "materials[0].jc_C",
                      ["only used with strength = \"johnson_cook\""]))
    d = STEEL_DECK.replace('material = "steel_4340"\n', 'material = "steel_4340"\np_spall = 1.0e9\n', 1)
    cases.append(case("positive p_spall", d, lib.line_of(d, r"^p_spall"), "materials[0].p_spall", ["must be < 0"]))
    d = STEEL_DECK.replace('material = "steel_4340"\n', 'material = "steel_4340"\np_spall = -1.0e9\np_min = -2e9\n', 1)
    cases.append(case("p_spall and p_min", d, lib.line_of(d, r"^p_spall"), "materials[0].p_spall", ["not both"]))
    d = STEEL_DECK.replace('material = "steel_4340"\n', 'material = "steel_4340"\nartificial_stress_eps = 2.0\n', 1)
    cases.append(case("artificial_stress_eps above 1", d, lib.line_of(d, r"^artificial_stress_eps"),
                      "materials[0].artificial_stress_eps", ["must be"]))
    d = STEEL_DECK.replace('material = "steel_4340"\n', 'material = "steel_4340"\nT_melt = 200.0\n', 1)
    cases.append(case("T_melt below T_room", d, lib.line_of(d, r"^T_melt"), "materials[0].T_melt",
                      ["must be above T_room"]))
    d = STEEL_DECK.replace('material = "steel_4340"\n',
                           'eos = "mie_gruneisen"\nrho0 = 7830.0\nC = 4578.0\nS1 = 1.33\nS2 = 0.0\nS3 = 0.0\n'
                           'gamma0 = 1.67\na = 0.43\nstrength = "elastic"\n', 1)
    cases.append(case("elastic solid without G", d, lib.line_of(d, r"^\[\[materials\]\]"), "materials[0].G",
                      ["required key is missing"]))
    d = (STEEL_DECK.replace('geometry = "1d"', 'geometry = "rz"').replace("min = [-0.01]", "min = [0.0, -0.01]")
         .replace("max = [0.02]", "max = [0.02, 0.02]").replace("min = [0.0]", "min = [0.0, 0.0]")
         .replace("max = [0.01]", "max = [0.01, 0.01]"))
    cases.append(case("solid in rz, ring formulation", d, lib.line_of(d, r"^\[\[materials\]\]"),
                      "materials[0].strength", ["rz_formulation = \"area\"", "strength = \"none\""]))

    # --- missing deck file (located at line 0, column 0)
    cases.append(case("missing deck file", None, 0, None, ["cannot open deck file"], col=0))
    # --- unreadable deck file: a folder (root reads any file), and a file
    # without read permission when not run as root
    cases.append(case("deck path is a folder", DIRECTORY, 0, None, ["cannot open deck file", "is a directory"],
                      col=0))
    if os.geteuid() != 0:
        cases.append(case("unreadable deck file", UNREADABLE, 0, None, ["cannot open deck file",
                                                                        "Permission denied"], col=0))

    # --- two materials: a shape whose particles all lie inside a later shape
    # of another material (carved away entirely: the enclosing shape must come
    # first, docs/deck.md 9)
    air = "[[materials]]\nname = \"air\"\neos = \"ideal_gas\"\ngamma = 1.4\n\n[[shapes]]\ntype = \"box\"\n" \
          "material = \"air\"\nmin = [-1.2]\nmax = [0.5]\nspacing = 0.02\ndensity = 1.0\npressure = 1.0\n\n[numerics]"
    d = lib.replace_once(base, "[numerics]", air)
    cases.append(case("shape carved away by a later shape of another material", d,
                      lib.line_of(d, r'^material = "gas"', 1), "shapes[0].material",
                      ["every particle of this shape lies inside the later shapes[2]", "list the enclosing shape first"]))

    # --- a charge outside the domain
    d = TNT_DECK.replace("max = [0.01]", "max = [0.03]", 1)
    cases.append(case("charge beyond the domain", d, lib.line_of(d, r"^max = \[0.03\]"), "shapes[0].max",
                      ["outside the [domain]"]))

    # --- zero particles: a sphere smaller than half the spacing holds no lattice point
    d = lib.replace_once(base, 'type = "box"\nmaterial = "gas"\nmin = [0.0]\nmax = [1.0]',
                         'type = "sphere"\nmaterial = "gas"\ncenter = [0.5]\nradius = 0.001')
    cases.append(case("shape with no particle", d, lib.line_of(d, r"^spacing = 0.08"), "shapes[1].spacing",
                      ["holds no lattice point"]))

    # --- a spacing so fine that the particles would not fit in memory
    d = lib.replace_once(base, "spacing = 0.01", "spacing = 1.0e-10")
    cases.append(case("particles beyond the physical memory", d, lib.line_of(d, r"^spacing = 1.0e-10"),
                      "shapes[0].spacing", ["increase the spacing"]))

    # --- a gauge arc whose step would make an absurd number of gauges (found
    # by the deck fuzzer: 1e-300 overflowed the int count)
    d = ARC_DECK.format(step="1e-300")
    cases.append(case("gauge arc step too small", d, lib.line_of(d, r"^step_deg"), "gauge_arcs[0].step_deg",
                      ["more than 10000", "increase step_deg"]))
    return cases


def check_stderr(c, chk, label, stderr, deck_path):
    lines = [l for l in stderr.splitlines() if l.strip()]
    if not chk.check(len(lines) == 1, f"{label}: expected exactly one stderr line, got {len(lines)}: {lines!r}"):
        if not lines:
            return
    m = ERROR_RE.match(lines[0])
    if not chk.check(m is not None, f"{label}: stderr line not 'blastsph: error: FILE:LINE:COL: ...': "
                                    f"{lines[0]!r}"):
        return
    chk.check(m["file"] == deck_path, f"{label}: error names file {m['file']!r}, expected {deck_path!r}")
    chk.check(int(m["line"]) == c["line"], f"{label}: error at line {m['line']}, expected {c['line']}: "
                                           f"{lines[0]!r}")
    col = int(m["col"])
    if c["col"] is not None:
        chk.check(col == c["col"], f"{label}: error at column {col}, expected {c['col']}: {lines[0]!r}")
    else:
        chk.check(col >= 1, f"{label}: column {col} is not 1-based: {lines[0]!r}")
    if c["key"] is not None:
        chk.check(m["rest"].startswith(f"key '{c['key']}': "),
                  f"{label}: error does not name key '{c['key']}': {lines[0]!r}")
    for part in c["contains"]:
        chk.check(part in m["rest"], f"{label}: message lacks {part!r}: {lines[0]!r}")


def main():
    exe, _ = lib.parse_args()
    chk = lib.Checker("test_deck_errors")
    # the reference deck itself must pass, or every case below proves nothing
    with lib.tempdir("deckok") as tmp:
        good = lib.write(os.path.join(tmp, "good.toml"), lib.sod_deck())
        p = lib.run(exe, ["check", good], cwd=tmp)
        chk.check(p.returncode == 0, f"reference deck: check failed: {lib.describe(p)}")

    for c in build_cases():
        with lib.tempdir("deckerr") as tmp:
            deck_path = os.path.join(tmp, "deck.toml")
            if c["deck"] is DIRECTORY:
                os.mkdir(deck_path)
            elif c["deck"] is UNREADABLE:
                lib.write(deck_path, lib.sod_deck())
                os.chmod(deck_path, 0)
            elif c["deck"] is not None:
                lib.write(deck_path, c["deck"])
            out = os.path.join(tmp, "out")
            for cmd in (["check", deck_path], ["run", deck_path, "-o", out]):
                label = f"{c['name']} [{cmd[0]}]"
                p = lib.run(exe, cmd, cwd=tmp, timeout=60)
                chk.check(p.returncode == 2, f"{label}: exit status {p.returncode}, expected 2 ({lib.describe(p)})")
                check_stderr(c, chk, label, p.stderr, deck_path)
                chk.check(not os.path.exists(out), f"{label}: output folder {out} was created")
                chk.check(not os.path.exists(os.path.join(tmp, "runs")), f"{label}: a runs/ folder was created")
                left = sorted(set(os.listdir(tmp)) - {"deck.toml"})
                chk.check(not left, f"{label}: files written beside the deck: {left}")
            print(f"checked: {c['name']}: {p.stderr.strip()}", flush=True)
    chk.finish()


if __name__ == "__main__":
    main()
