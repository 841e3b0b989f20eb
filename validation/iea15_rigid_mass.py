"""The rigid-body mass of the IEA 15 MW turbine on the VolturnUS-S from its ElastoDyn files, as
the ``[[bodies]]`` of ``cases/iea15_volturnus.toml``: platform, tower (its distributed mass),
yaw bearing, nacelle, hub and the three blades (their distributed mass, coned and tilted), each
one body about the platform reference point at the SWL (PtfmRefzt = 0), body axes x downwind,
z up. Standard library only.

    python3 validation/iea15_rigid_mass.py            # prints the [[bodies]] tables
    python3 validation/iea15_rigid_mass.py --json tests/data/iea15_rigid_mass.json

The JSON holds every body's mass, centre and inertia tensor at full precision: the reference of
``tests/openfast.rs``, which reads the same files through vfmoor's ElastoDyn reader.

Geometry (ElastoDyn's, ``modules/elastodyn/src/ElastoDyn.f90``, ``SetCoordSy``): the shaft's
downwind axis c1 = cos(ShftTilt) x + sin(ShftTilt) z (ShftTilt < 0: the downwind end low, the
rotor's end up), the rotor apex OverHang c1 from the point Twr2Shft above the tower top, at
x = OverHang cos(ShftTilt), z = TowerHt + Twr2Shft + OverHang sin(ShftTilt) (150.0 m, the
published hub height); a blade element at span r from the apex lies at r cos(PreCone) along the
blade's radial direction cos(az) c2 + sin(az) c3 (c2 = -sin(ShftTilt) x + cos(ShftTilt) z, c3 =
-y) and r sin(PreCone) along c1 (negative PreCone leans the blades upwind); the three blades at
azimuths 0, 120, 240 deg from up. The nacelle has only the yaw inertia ElastoDyn gives it
(NacYIner, about the yaw axis; its own part is NacYIner less the parallel-axis term of its
centre's distance from the axis); the tower is a line mass (no inertia about its axis); the
hub's HubIner is about the shaft. TMassDen and BMassDen are scaled by AdjTwMa and AdjBlMs, and
each blade's TipMass sits at TipRad."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

DATA = Path(__file__).resolve().parent.parent / "cases" / "data" / "iea15_umainesemi"
ED = DATA / "IEA-15-240-RWT-UMaineSemi_ElastoDyn.dat"
TOWER = DATA / "IEA-15-240-RWT-UMaineSemi_ElastoDyn_tower.dat"
# The blade file where ElastoDyn's BldFile1 names it: ../IEA-15-240-RWT/, as in the repository.
BLADE = DATA.parent / "IEA-15-240-RWT" / "IEA-15-240-RWT_ElastoDyn_blade.dat"


def values(path):
    """Every `value  NAME  - comment` line of an OpenFAST input file, by name, with its line."""
    out = {}
    for n, line in enumerate(path.read_text().splitlines(), 1):
        parts = line.split()
        if len(parts) >= 2:
            try:
                out[parts[1]] = (float(parts[0]), n)
            except ValueError:
                pass
    return out


def table(path, first_header, columns):
    """The numeric rows after the header line that starts with `first_header` (and its units)."""
    lines = path.read_text().splitlines()
    start = next(i for i, l in enumerate(lines) if l.split()[:1] == [first_header]) + 2
    rows = []
    for l in lines[start:]:
        try:
            rows.append([float(x) for x in l.split()[:columns]])
        except ValueError:
            break
    return rows


def trapezoid(xs, ys):
    return sum((xs[i + 1] - xs[i]) * (ys[i] + ys[i + 1]) / 2 for i in range(len(xs) - 1))


def refine(xs, ys, n=20):
    """Linear interpolation of a station table onto n points per interval (the mass density is
    linear between stations in ElastoDyn's input, which its own modes then resample)."""
    fx, fy = [], []
    for i in range(len(xs) - 1):
        for k in range(n):
            s = k / n
            fx.append(xs[i] + s * (xs[i + 1] - xs[i]))
            fy.append(ys[i] + s * (ys[i + 1] - ys[i]))
    return fx + [xs[-1]], fy + [ys[-1]]


def point_masses_body(name, pts, own_inertia=None):
    """One body from point masses [(m, x, y, z)]: mass, centre, inertia about its centre (full)."""
    m = sum(p[0] for p in pts)
    c = [sum(p[0] * p[k + 1] for p in pts) / m for k in range(3)]
    j = [[0.0] * 3 for _ in range(3)]
    for pm, *x in pts:
        d = [x[k] - c[k] for k in range(3)]
        r2 = sum(v * v for v in d)
        for a in range(3):
            for b in range(3):
                j[a][b] += pm * ((r2 if a == b else 0.0) - d[a] * d[b])
    if own_inertia:
        for a in range(3):
            for b in range(3):
                j[a][b] += own_inertia[a][b]
    return name, m, c, j


def bodies():
    v = values(ED)
    g = lambda k: v[k][0]
    tilt, cone = math.radians(g("ShftTilt")), math.radians(g("PreCone(1)"))
    top = g("TowerHt")
    apex = (g("OverHang") * math.cos(tilt), 0.0, top + g("Twr2Shft") + g("OverHang") * math.sin(tilt))
    out = []
    # Platform: mass, CM and inertias about its CM (ElastoDyn's PtfmMass, PtfmCM*, Ptfm*Iner).
    jp = [[g("PtfmRIner"), 0, 0], [0, g("PtfmPIner"), 0], [0, 0, g("PtfmYIner")]]
    out.append(("platform", g("PtfmMass"), [g("PtfmCMxt"), g("PtfmCMyt"), g("PtfmCMzt")], jp))
    # Tower: TMassDen over HtFract from TowerBsHt to TowerHt, a line mass on the z axis.
    t = table(TOWER, "HtFract", 2)
    h = top - g("TowerBsHt")
    zs, ms = refine([g("TowerBsHt") + r[0] * h for r in t], [r[1] * g("AdjTwMa") if "AdjTwMa" in v else r[1] for r in t])
    pts = [(ms[i] * (zs[i + 1] - zs[i]) / 2 + ms[i + 1] * (zs[i + 1] - zs[i]) / 2, 0.0, 0.0, (zs[i] + zs[i + 1]) / 2)
           for i in range(len(zs) - 1)]
    out.append(point_masses_body("tower", pts))
    out.append(("yaw bearing", g("YawBrMass"), [0.0, 0.0, top], [[0] * 3 for _ in range(3)]))
    own_yaw = g("NacYIner") - g("NacMass") * (g("NacCMxn") * g("NacCMxn") + g("NacCMyn") * g("NacCMyn"))
    out.append(("nacelle", g("NacMass"), [g("NacCMxn"), g("NacCMyn"), top + g("NacCMzn")],
                [[0, 0, 0], [0, 0, 0], [0, 0, own_yaw]]))
    # Hub: HubMass at HubCM from the apex along the shaft, HubIner about the shaft (tilted).
    ex = (math.cos(tilt), 0.0, math.sin(tilt))  # c1: the shaft, downwind (and down for ShftTilt < 0)
    hub_c = [apex[k] + g("HubCM") * ex[k] for k in range(3)]
    ji = [[g("HubIner") * ex[a] * ex[b] for b in range(3)] for a in range(3)]
    out.append(("hub", g("HubMass"), hub_c, ji))
    # Blades: BMassDen over BlFract from HubRad to TipRad, three at 120 deg, coned and tilted.
    b = table(BLADE, "BlFract", 4)
    bv = values(BLADE)
    adj = bv["AdjBlMs"][0] if "AdjBlMs" in bv else 1.0
    span = g("TipRad") - g("HubRad")
    rs, ms = refine([g("HubRad") + r[0] * span for r in b], [r[3] * adj for r in b])
    c2 = (-math.sin(tilt), 0.0, math.cos(tilt))  # up in the rotor plane
    c3 = (0.0, -1.0, 0.0)
    pts = []
    for k, az in enumerate((0.0, 120.0, 240.0)):
        ca, sa = math.cos(math.radians(az)), math.sin(math.radians(az))
        radial = [ca * c2[i] + sa * c3[i] for i in range(3)]
        axis = [math.cos(cone) * radial[i] + math.sin(cone) * ex[i] for i in range(3)]
        for i in range(len(rs) - 1):
            dm = (ms[i] + ms[i + 1]) / 2 * (rs[i + 1] - rs[i])
            r = (rs[i] + rs[i + 1]) / 2
            pts.append((dm, *[apex[j] + r * axis[j] for j in range(3)]))
        tip = v.get(f"TipMass({k + 1})", (0.0, 0))[0]
        if tip:
            pts.append((tip, *[apex[j] + g("TipRad") * axis[j] for j in range(3)]))
    out.append(point_masses_body("blades", pts))
    return out, apex


def main():
    bs, apex = bodies()
    if sys.argv[1:2] == ["--json"]:
        doc = {
            "source": "validation/iea15_rigid_mass.py from cases/data/iea15_umainesemi/ (ElastoDyn, its tower "
            "file) and cases/data/IEA-15-240-RWT/ (the blade file); about the platform reference point, x "
            "downwind, z up; inertia: the tensor about each body's centre [kg m2]",
            "apex_m": apex,
            "bodies": [{"name": n, "mass_kg": m, "cm_m": c, "inertia_kg_m2": j} for n, m, c, j in bs],
        }
        Path(sys.argv[2]).write_text(json.dumps(doc, indent=1) + "\n")
        return
    total = sum(b[1] for b in bs)
    cz = sum(b[1] * b[2][2] for b in bs) / total
    cx = sum(b[1] * b[2][0] for b in bs) / total
    print(f"# rotor apex ({apex[0]:.4f}, 0, {apex[2]:.4f}) m; total mass {total:.1f} kg, "
          f"centre of mass x {cx:.4f} m, z {cz:.4f} m")
    for name, m, c, j in bs:
        print(f'[[bodies]]\nname = "{name}"\nmass = {m:.1f}\ncm = [{c[0]:.4f}, {c[1]:.4f}, {c[2]:.4f}]')
        print(f"inertia = [{j[0][0]:.6e}, {j[1][1]:.6e}, {j[2][2]:.6e}, {-j[0][1]:.6e}, {-j[0][2]:.6e}, {-j[1][2]:.6e}]\n")


if __name__ == "__main__":
    main()
