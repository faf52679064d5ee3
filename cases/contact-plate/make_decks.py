#!/usr/bin/python3
"""Writes the four decks of the underwater contact explosion on a steel plate
(cases/contact-plate/README.md; issue 10, docs/theory/solids.md 14):

    2to1-point-top.toml     l:2r = 2:1, point initiation on the axis at the upper end
    2to1-point-bottom.toml  l:2r = 2:1, point initiation on the axis at the lower end
    2to1-plane-bottom.toml  l:2r = 2:1, plane initiation over the lower end face
    1to1-plane-bottom.toml  l:2r = 1:1, plane initiation over the lower end face

Everything but the charge and its detonator is the same in the four decks,
which is why they are written by one script: edit the constants here and run

    /usr/bin/python3 cases/contact-plate/make_decks.py [OUT_DIR]

(OUT_DIR defaults to this folder; the shipped decks are its output).
The charge of `M` kg at rho0 = 1630 kg/m^3 has the volume V = M / rho0, and
a cylinder of radius r and length l = k 2r has V = 2 k pi r^3, so
r = (V / (2 k pi))^(1/3).
"""
import math
import os
import sys

M_TNT = 1.26           # kg (cases.md D)
RHO_TNT = 1630.0       # kg/m^3, the library `tnt`
PLATE_R = 0.8          # m
PLATE_T = 0.024        # m
WATER_R = 0.5          # m, the hemisphere on the charge side (README "Choices")
DX = 2.4e-3            # m, one spacing for all shapes (README "Resolution")
T_END = 2.4e-4         # s
DOMAIN = ([0.0, -0.5], [0.85, 0.55])

VARIANTS = [
    # name, l / 2r, detonator kind, end
    ("2to1-point-top", 2.0, "point", "top"),
    ("2to1-point-bottom", 2.0, "point", "bottom"),
    ("2to1-plane-bottom", 2.0, "plane", "bottom"),
    ("1to1-plane-bottom", 1.0, "plane", "bottom"),
]


def charge(k):
    r = (M_TNT / RHO_TNT / (2.0 * k * math.pi)) ** (1.0 / 3.0)
    return r, 2.0 * k * r


def detonator(kind, end, r, l):
    z = l if end == "top" else 0.0
    if kind == "point":
        return f'[[detonators]]\ntype = "point"\nposition = [0.0, {z:.6f}]\n'
    return (f'[[detonators]]\ntype = "line"             # the end face: in RZ a segment on z = const from the\n'
            f'start = [0.0, {z:.6f}]     # axis is a disc (docs/deck.md 16.2)\nend = [{r:.6f}, {z:.6f}]\n')


PLATE_VIEW = "[[-0.4, -0.2], [0.4, 0.05]]"
IMAGES = [  # name, field, material, time [s], range, colormap, region
    ("water_pressure", "pressure", "water", "1.5e-4", "[0.0, 5.0e8]", "inferno", "[[-0.5, -0.1], [0.5, 0.5]]"),
    ("plate_von_mises", "von_mises_stress", "steel", "1.5e-4", "[0.0, 1.5e9]", "viridis", PLATE_VIEW),
    ("plate_failed", "failed", "steel", "2.4e-4", "[0.0, 1.0]", "coolwarm", PLATE_VIEW),
]


def images():
    return "\n".join(f"""[[images]]
name = "{n}"
field = "{f}"
material = "{m}"
times = [{t}]
range = {r}
colormap = "{c}"
region = {g}
units = "m"
""" for n, f, m, t, r, c, g in IMAGES)


def deck(name, k, kind, end):
    r, l = charge(k)
    where = "upper end (away from the plate)" if end == "top" else "lower end (on the plate)"
    init = "point initiation on the axis at the" if kind == "point" else "plane initiation over the whole"
    return f"""# Underwater contact explosion on a steel plate (issue 10, cases.md D;
# cases/contact-plate/README.md): variant {name}. Written by make_decks.py.
# A {M_TNT} kg `tnt` cylinder, l:2r = {k:g}:1 (r = {r:.6f} m, l = {l:.6f} m),
# axis on the z axis, standing on the centre of a circular `steel_4340` plate
# (radius {PLATE_R} m, thickness {PLATE_T} m, top face z = 0, free edge,
# vacuum below: air is not modelled), in a water hemisphere of radius
# {WATER_R} m on the charge side; {init} {where}.
# Strength in rz needs the area formulation (docs/theory/solids.md 11).
# Scale 1: dx = {DX * 1e3:g} mm for all shapes ({PLATE_T / DX:g} particles through the plate).
units = "SI"
title = "contact explosion on a steel plate: {name}"
geometry = "rz"

[domain]
min = [{DOMAIN[0][0]}, {DOMAIN[0][1]}]
max = [{DOMAIN[1][0]}, {DOMAIN[1][1]}]

[[materials]]
name = "water"
material = "water"

[[materials]]
name = "tnt"
material = "tnt"

[[materials]]
name = "steel"
material = "steel_4340"
eps_fail = 0.3
# docs/theory/solids.md 11: in rz the artificial stress is not balanced next
# to the axis (a radial force of order R_rr/(rho r)) and made the Taylor bar's
# axis rings unstable; the bent plate is in tension, so it is off here too
artificial_stress = false

[[shapes]]
type = "sphere"
material = "water"
center = [0.0, 0.0]
radius = {WATER_R}
half = [0.0, 1.0]         # the hemisphere z >= 0 (docs/deck.md 5)
spacing = {DX:g}
density = 1000.0

[[shapes]]
type = "box"              # the plate; below the water, carves nothing
material = "steel"
min = [0.0, {-PLATE_T}]
max = [{PLATE_R}, 0.0]
spacing = {DX:g}
density = 7830.0
internal_energy = 0.0

[[shapes]]
type = "box"              # the charge: carves its particles out of the water
material = "tnt"
min = [0.0, 0.0]
max = [{r:.6f}, {l:.6f}]
spacing = {DX:g}
density = {RHO_TNT}

{detonator(kind, end, r, l)}
[numerics]
rz_formulation = "area"
axis = "mirror"
alpha = 1.0
beta = 10.0
t_end = {T_END}

[output]
interval = 1.0e-5
fields = ["velocity", "density", "pressure", "material", "id", "von_mises_stress", "plastic_strain",
          "failed", "displacement_x", "displacement_y", "initial_x", "initial_y"]

{images()}"""


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    for name, k, kind, end in VARIANTS:
        with open(os.path.join(out, name + ".toml"), "w", encoding="utf-8") as f:
            f.write(deck(name, k, kind, end))
        r, l = charge(k)
        print(f"{name}: r = {r * 1e3:.2f} mm, l = {l * 1e3:.2f} mm")


if __name__ == "__main__":
    main()
