#!/usr/bin/env python3
"""Writes the two muscle sets and the Rajagopal 2016 reference moment arms (shared reference data).

Sub-commands (REF is the shared reference folder, holding literature.md and data/opensim/):
  tools/make_muscle_sets.py sets REF         -> data/muscles/soni2006_set_a.csv, mo2018_set_b.csv
  tools/make_muscle_sets.py moment-arms REF  -> tests/validation/data/rajagopal2016_moment_arms.csv
  tools/make_muscle_sets.py all REF          -> both
REF defaults to ../shared/reference next to the repository. --out-dir DIR writes elsewhere
(the file names stay). Python 3 standard library only.

`sets` maps every path point of the source OpenSim muscle (Rajagopal 2016, or gait2392 for the four
muscles Rajagopal lacks) into our unscaled segment frames (see FRAMES below and the file headers).
`moment-arms` evaluates path lengths in the ORIGINAL Rajagopal frames and joint kinematics (walker
knee and patellofemoral splines, pin ankle, hip rotations), independently of our mapping.
OpenSim's SimmSpline is not a natural cubic spline: it is the Forsythe-Malcolm-Moler spline (end
third derivatives from divided differences) with linear extrapolation outside the knots
(opensim-core OpenSim/Common/SimmSpline.cpp); simm_spline() below reproduces it.
"""
import argparse
import csv
import math
import os
import re
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# --- Our model's frames (Lenhart et al. 2015 model; rigid/LowerLimb.cpp), right leg, unscaled, m.
H_OURS = (-0.0673, -0.0832, 0.0924)      # right hip centre in our pelvis frame
K_OURS = (-0.00555, -0.37418, -0.00117)  # knee centre in our femur frame (origin at the hip)
A_OURS = (-0.00408, -0.40331, 0.0)       # ankle centre in our tibia frame (origin at the knee)
P_OURS = (0.053, 0.005, 0.004)           # our patella origin from the knee centre, femur axes

# Rajagopal 2016 joint values restated by the brief; checked against rajagopal2016_joints.csv.
H_RAJ_BRIEF = (-0.0563, -0.0785, 0.0773)
K_RAJ_BRIEF = (-0.0081, -0.408, -0.0027)
K_TIB_RAJ_BRIEF = (-0.0081, -0.0035, -0.0015)
A_RAJ_BRIEF = (-0.01, -0.40, 0.0)
H_G_BRIEF = (-0.0707, -0.0661, 0.0835)

SIGMA_A = 70.0   # N/cm^2, Soni 2006
SIGMA_B = 0.5    # MPa = N/mm^2, Mo 2018

# --- Set A: Soni 2006 Table A.1 name -> (our name, source model, source muscle).
SET_A = {
    "vastus lateralis": ("vastus_lateralis", "raj", "vaslat_r"),
    "vastus intermedius": ("vastus_intermedius", "raj", "vasint_r"),
    "vastus medialis": ("vastus_medialis", "raj", "vasmed_r"),
    "rectus femoris": ("rectus_femoris", "raj", "recfem_r"),
    "soleus": ("soleus", "raj", "soleus_r"),
    "gastrocnemius medialis": ("gastrocnemius_medialis", "raj", "gasmed_r"),
    "gastrocnemius lateralis": ("gastrocnemius_lateralis", "raj", "gaslat_r"),
    "flexor hallucis longus": ("flexor_hallucis_longus", "raj", "fhl_r"),
    "flexor digitorum longus": ("flexor_digitorum_longus", "raj", "fdl_r"),
    "tibialis posterior": ("tibialis_posterior", "raj", "tibpost_r"),
    "biceps femoris long head": ("biceps_femoris_long_head", "raj", "bflh_r"),
    "biceps femoris short head": ("biceps_femoris_short_head", "raj", "bfsh_r"),
    "semimembranosus": ("semimembranosus", "raj", "semimem_r"),
    "semitendinosus": ("semitendinosus", "raj", "semiten_r"),
    "tibialis anterior": ("tibialis_anterior", "raj", "tibant_r"),
    "extensor digitorum longus": ("extensor_digitorum_longus", "raj", "edl_r"),
    "extensor hallucis longus": ("extensor_hallucis_longus", "raj", "ehl_r"),
    "gracilis": ("gracilis", "raj", "grac_r"),
    "adductor brevis 1": ("adductor_brevis_1", "raj", "addbrev_r"),
    "adductor brevis 2": ("adductor_brevis_2", "raj", "addbrev_r"),
    "adductor longus": ("adductor_longus", "raj", "addlong_r"),
    "adductor magnus 1": ("adductor_magnus_1", "raj", "addmagProx_r"),
    "adductor magnus 2": ("adductor_magnus_2", "raj", "addmagMid_r"),
    "adductor magnus 3": ("adductor_magnus_3", "raj", "addmagIsch_r"),  # not addmagDist: header
    "peroneus brevis": ("peroneus_brevis", "raj", "perbrev_r"),
    "peroneus longus": ("peroneus_longus", "raj", "perlong_r"),
    "peroneus tertius": ("peroneus_tertius", "g2392", "per_tert_r"),
    "piriformis": ("piriformis", "raj", "piri_r"),
    "pectineus": ("pectineus", "g2392", "pect_r"),
    "obturator internus": ("obturator_internus", "g2392", "gem_r"),
    "obturator externus": ("obturator_externus", "g2392", "quad_fem_r"),
    "sartorius": ("sartorius", "raj", "sart_r"),
    "tensor fasciae latae": ("tensor_fasciae_latae", "raj", "tfl_r"),
    "gluteus maximus": ("gluteus_maximus", "raj", "glmax2_r"),
    "gluteus medius 1": ("gluteus_medius_1", "raj", "glmed1_r"),
    "gluteus medius 2": ("gluteus_medius_2", "raj", "glmed2_r"),
    "gluteus medius 3": ("gluteus_medius_3", "raj", "glmed3_r"),
    "gluteus minimus 1": ("gluteus_minimus_1", "raj", "glmin1_r"),
    "gluteus minimus 2": ("gluteus_minimus_2", "raj", "glmin2_r"),
    "gluteus minimus 3": ("gluteus_minimus_3", "raj", "glmin3_r"),
}

# --- Set B: Mo 2018 Table 3 name -> (our name, Rajagopal muscle).
SET_B = {
    "sartorius": ("sartorius", "sart_r"),
    "rectus femoris": ("rectus_femoris", "recfem_r"),
    "vastus intermedius": ("vastus_intermedius", "vasint_r"),
    "vastus lateralis": ("vastus_lateralis", "vaslat_r"),
    "vastus medialis": ("vastus_medialis", "vasmed_r"),
    "gracilis": ("gracilis", "grac_r"),
    "adductor magnus": ("adductor_magnus", "addmagMid_r"),
    "biceps femoris long head": ("biceps_femoris_long_head", "bflh_r"),
    "biceps femoris short head": ("biceps_femoris_short_head", "bfsh_r"),
    "semitendinosus": ("semitendinosus", "semiten_r"),
    "semimembranosus": ("semimembranosus", "semimem_r"),
    "tibialis anterior": ("tibialis_anterior", "tibant_r"),
    "extensor digitorum longus": ("extensor_digitorum_longus", "edl_r"),
    "extensor hallucis longus": ("extensor_hallucis_longus", "ehl_r"),
    "peroneus longus": ("peroneus_longus", "perlong_r"),
    "peroneus brevis": ("peroneus_brevis", "perbrev_r"),
    "gastrocnemius lateral head": ("gastrocnemius_lateralis", "gaslat_r"),
    "gastrocnemius medial head": ("gastrocnemius_medialis", "gasmed_r"),
    "soleus": ("soleus", "soleus_r"),
    "tibialis posterior": ("tibialis_posterior", "tibpost_r"),
    "flexor digitorum longus": ("flexor_digitorum_longus", "fdl_r"),
    "flexor hallucis longus": ("flexor_hallucis_longus", "fhl_r"),
}


# ------------------------------------------------------------------------------------------------
# Small vector helpers (tuples of 3 floats).
def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def mul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def matvec(R, v):
    return tuple(R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2] for i in range(3))


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(A):
    return [[A[j][i] for j in range(3)] for i in range(3)]


def axis_angle(axis, angle):
    """Rotation matrix about a (normalised here) axis by angle (rad), right-handed."""
    n = norm(axis)
    x, y, z = (axis[0] / n, axis[1] / n, axis[2] / n)
    c, s, t = math.cos(angle), math.sin(angle), 1.0 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def body_xyz(o):
    """OpenSim frame orientation: body-fixed X-Y-Z rotation sequence."""
    return matmul(matmul(axis_angle((1, 0, 0), o[0]), axis_angle((0, 1, 0), o[1])),
                  axis_angle((0, 0, 1), o[2]))


def fmt(v):
    s = f"{v:.7f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "", "-") else s


def close(a, b, tol=1e-9):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


# ------------------------------------------------------------------------------------------------
# OpenSim SimmSpline (opensim-core OpenSim/Common/SimmSpline.cpp, calcCoefficients/calcValue).
class SimmSpline:
    def __init__(self, x, y):
        n = len(x)
        assert n >= 2 and n == len(y)
        self.x, self.y = list(x), list(y)
        b, c, d = [0.0] * n, [0.0] * n, [0.0] * n
        if n == 2:
            b[0] = b[1] = (y[1] - y[0]) / (x[1] - x[0])
        else:
            nm1, nm2 = n - 1, n - 2
            d[0] = x[1] - x[0]
            c[1] = (y[1] - y[0]) / d[0]
            for i in range(1, nm1):
                d[i] = x[i + 1] - x[i]
                b[i] = 2.0 * (d[i - 1] + d[i])
                c[i + 1] = (y[i + 1] - y[i]) / d[i]
                c[i] = c[i + 1] - c[i]
            b[0] = -d[0]
            b[nm1] = -d[nm2]
            c[0] = c[nm1] = 0.0
            if n > 3:
                d31, d20 = x[3] - x[1], x[2] - x[0]
                d1, d2 = x[nm1] - x[n - 3], x[nm2] - x[n - 4]
                d30, d3 = x[3] - x[0], x[nm1] - x[n - 4]
                c[0] = c[2] / d31 - c[1] / d20
                c[nm1] = c[nm2] / d1 - c[n - 3] / d2
                c[0] = c[0] * d[0] * d[0] / d30
                c[nm1] = -c[nm1] * d[nm2] * d[nm2] / d3
            for i in range(1, n):
                t = d[i - 1] / b[i - 1]
                b[i] -= t * d[i - 1]
                c[i] -= t * c[i - 1]
            c[nm1] /= b[nm1]
            for j in range(nm1):
                i = nm2 - j
                c[i] = (c[i] - d[i] * c[i + 1]) / b[i]
            b[nm1] = (y[nm1] - y[nm2]) / d[nm2] + d[nm2] * (c[nm2] + 2.0 * c[nm1])
            for i in range(nm1):
                b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i])
                d[i] = (c[i + 1] - c[i]) / d[i]
                c[i] *= 3.0
            c[nm1] *= 3.0
            d[nm1] = d[nm2]
        self.b, self.c, self.d = b, c, d

    def __call__(self, q):
        x, y, n = self.x, self.y, len(self.x)
        if q < x[0]:
            return y[0] + (q - x[0]) * self.b[0]
        if q > x[-1]:
            return y[-1] + (q - x[-1]) * self.b[-1]
        k = 0
        while k < n - 2 and q > x[k + 1]:
            k += 1
        dx = q - x[k]
        return y[k] + dx * (self.b[k] + dx * (self.c[k] + dx * self.d[k]))


class Linear:
    def __init__(self, a, b):
        self.a, self.b = a, b

    def __call__(self, q):
        return self.a * q + self.b


class Const:
    def __init__(self, v):
        self.v = v

    def __call__(self, q):
        return self.v


# ------------------------------------------------------------------------------------------------
# Reading the reference files.
def vec(s):
    v = tuple(float(t) for t in s.split())
    assert len(v) == 3, s
    return v


def read_joints(path):
    """joint name -> dict(parent, p_off, p_ori, child, c_off, c_ori, axes=[(name, axis, coord, fn)])."""
    joints = {}
    for r in csv.DictReader(open(path)):
        axes = []
        for part in r["transform_axes"].split(" | "):
            part = part.strip()
            if not part:
                continue
            m = re.match(r"(\w+):ax\(([^)]*)\) q=(\S*) (.*)$", part)
            assert m, part
            name, ax, coord, fs = m.group(1), vec(m.group(2)), m.group(3), m.group(4).strip()
            if fs.startswith("const="):
                fn = Const(float(fs[6:]))
            elif fs.startswith("lin["):
                a, b = (float(t) for t in fs[4:-1].split())
                fn = Linear(a, b)
            elif fs.startswith("spline"):
                ms = re.match(r"spline x=\[([^\]]*)\] y=\[([^\]]*)\]", fs)
                fn = SimmSpline([float(t) for t in ms.group(1).split()],
                                [float(t) for t in ms.group(2).split()])
            else:
                raise ValueError(f"{path}: unknown function '{fs}' in {r['joint']}")
            axes.append((name, ax, coord, fn))
        joints[r["joint"]] = dict(type=r["type"], parent=r["parent_body"],
                                  p_off=vec(r["parent_offset_xyz"]),
                                  p_ori=vec(r["parent_orient_xyz_rad"]), child=r["child_body"],
                                  c_off=vec(r["child_offset_xyz"]),
                                  c_ori=vec(r["child_orient_xyz_rad"]), axes=axes)
    return joints


def read_paths(path):
    """muscle -> list of (kind, body, (x, y, z), condition)."""
    paths = {}
    for r in csv.DictReader(open(path)):
        pt = None
        if r["kind"] != "MovingPathPoint":
            pt = (float(r["x"]), float(r["y"]), float(r["z"]))
        paths.setdefault(r["muscle"], []).append(
            (int(r["idx"]), r["kind"], r["body"], pt, r["condition_or_functions"]))
    for m in paths:
        paths[m].sort()
        assert [p[0] for p in paths[m]] == list(range(len(paths[m]))), m
        paths[m] = [p[1:] for p in paths[m]]
    return paths


def read_muscles(path):
    return {r["muscle"]: r for r in csv.DictReader(open(path))}


def md_table(text, heading):
    """Rows (lists of cells) of the first markdown table after the heading that starts with `heading`."""
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith(heading))
    rows, seen = [], False
    for l in lines[start + 1:]:
        if l.startswith("|"):
            seen = True
            cells = [c.strip() for c in l.strip().strip("|").split("|")]
            if all(re.fullmatch(r"-+", c) for c in cells):
                continue
            rows.append(cells)
        elif seen:
            break
    return rows[0], rows[1:]


def read_set_a(lit):
    head, rows = md_table(lit, "### Muscle set A")
    assert head == ["muscle", "PCSA cm²", "L_opt mm", "F_max N", "N_a"], head
    out = [(r[0], float(r[1]), float(r[2]), float(r[3]), float(r[4])) for r in rows]
    assert len(out) == 40, len(out)
    return out


def read_set_b(lit):
    head, rows = md_table(lit, "### Muscle set B")
    assert head == ["muscle", "PCSA mm²", "F_max N"] * 2, head
    out = []
    for k in (0, 3):  # the left column top to bottom, then the right one
        for r in rows:
            out.append((r[k], float(r[k + 1]), float(r[k + 2])))
    assert len(out) == 22, len(out)
    return out


class Ref:
    def __init__(self, ref):
        d = os.path.join(ref, "data", "opensim")
        self.dir = d
        self.lit = open(os.path.join(ref, "literature.md"), encoding="utf-8").read()
        self.rj = read_joints(os.path.join(d, "rajagopal2016_joints.csv"))
        self.rp = read_paths(os.path.join(d, "rajagopal2016_musclepaths.csv"))
        self.rm = read_muscles(os.path.join(d, "rajagopal2016_muscles.csv"))
        self.gj = read_joints(os.path.join(d, "gait2392_joints.csv"))
        self.gp = read_paths(os.path.join(d, "gait2392_musclepaths.csv"))
        self.gm = read_muscles(os.path.join(d, "gait2392_muscles.csv"))


def axis_fn(joint, name):
    for n, ax, coord, fn in joint["axes"]:
        if n == name:
            return ax, coord, fn
    raise KeyError(name)


# ------------------------------------------------------------------------------------------------
# Mapping into our frames.
class Mapping:
    def __init__(self, ref):
        rj, gj = ref.rj, ref.gj
        hip, knee, pf = rj["hip_r"], rj["walker_knee_r"], rj["patellofemoral_r"]
        ankle, subt, mtp = rj["ankle_r"], rj["subtalar_r"], rj["mtp_r"]
        self.H_raj = hip["p_off"]
        self.K_raj = knee["p_off"]
        self.K_tib_raj = knee["c_off"]
        self.A_raj = ankle["p_off"]
        assert close(self.H_raj, H_RAJ_BRIEF) and close(self.K_raj, K_RAJ_BRIEF)
        assert close(self.K_tib_raj, K_TIB_RAJ_BRIEF) and close(self.A_raj, A_RAJ_BRIEF)
        # The knee and the patellofemoral joint share the femur point (the knee centre).
        assert close(pf["p_off"], self.K_raj) and close(pf["c_off"], (0, 0, 0))
        assert close(pf["p_ori"], (0, 0, 0)) and close(pf["c_ori"], (0, 0, 0))
        # At zero angle the walker knee, ankle, subtalar and mtp child frames coincide with their
        # parent frames (same orientation on both sides, functions zero at q = 0): no rotation.
        for j in (knee, ankle, subt, mtp):
            assert close(j["p_ori"], j["c_ori"]), j
        for j in (ankle, subt, mtp, gj["ankle_r"], gj["subtalar_r"], gj["mtp_r"], gj["hip_r"]):
            assert close(j["c_off"], (0, 0, 0)), j
        for n, ax, coord, fn in knee["axes"]:
            assert abs(fn(0.0)) < 1e-12, n
        # Patella origin from the knee centre at extension, and its rotation there.
        self.P_raj = tuple(axis_fn(pf, t)[2](0.0) for t in ("translation1", "translation2",
                                                             "translation3"))
        assert [axis_fn(pf, t)[0] for t in ("translation1", "translation2", "translation3")] == \
            [(1, 0, 0), (0, 1, 0), (0, 0, 1)]
        ax, _, fn = axis_fn(pf, "rotation1")
        self.pat_rot0 = fn(0.0)
        self.R_pat0 = axis_angle(ax, self.pat_rot0)
        self.S_raj = subt["p_off"]
        self.M_raj = mtp["p_off"]
        self.s_f = norm(K_OURS) / norm(self.K_raj)
        self.s_t = norm(A_OURS) / norm(sub(self.A_raj, self.K_tib_raj))
        # gait2392: hip, knee centre (tibia origin) at 0 deg, ankle, subtalar, mtp.
        self.H_g = gj["hip_r"]["p_off"]
        assert close(self.H_g, H_G_BRIEF)
        gk = gj["knee_r"]
        assert close(gk["p_off"], (0, 0, 0)) and close(gk["c_off"], (0, 0, 0))
        self.K_g = (axis_fn(gk, "translation1")[2](0.0), axis_fn(gk, "translation2")[2](0.0),
                    axis_fn(gk, "translation3")[2](0.0))
        self.A_g = gj["ankle_r"]["p_off"]
        assert close(self.A_g, (0, -0.43, 0))
        self.S_g = gj["subtalar_r"]["p_off"]
        self.M_g = gj["mtp_r"]["p_off"]
        self.s_fg = norm(K_OURS) / norm(self.K_g)
        self.s_tg = norm(A_OURS) / norm(self.A_g)

    def raj(self, body, p):
        if body == "pelvis":
            return "pelvis", add(H_OURS, sub(p, self.H_raj))
        if body == "femur_r":
            return "femur", mul(p, self.s_f)
        if body == "tibia_r":
            return "tibia", mul(sub(p, self.K_tib_raj), self.s_t)
        if body == "patella_r":
            return "patella", sub(mul(add(self.P_raj, matvec(self.R_pat0, p)), self.s_f), P_OURS)
        if body == "calcn_r":
            return "foot", add(self.S_raj, p)
        if body == "toes_r":
            return "foot", add(add(self.S_raj, self.M_raj), p)
        raise ValueError(f"Rajagopal body {body} not mapped")

    def g2392(self, body, p):
        if body == "pelvis":
            return "pelvis", add(H_OURS, sub(p, self.H_g))
        if body == "femur_r":
            return "femur", mul(p, self.s_fg)
        if body == "tibia_r":
            return "tibia", mul(p, self.s_tg)
        if body == "calcn_r":
            return "foot", add(self.S_g, p)
        if body == "toes_r":
            return "foot", add(add(self.S_g, self.M_g), p)
        raise ValueError(f"gait2392 body {body} not mapped")


def map_path(ref, mp, model, muscle):
    pts = (ref.rp if model == "raj" else ref.gp)[muscle]
    out = []
    for kind, body, p, cond in pts:
        # None of the muscles used has a conditional or moving point (asserted); all are fixed.
        assert kind == "PathPoint", f"{muscle}: {kind} not handled"
        out.append(mp.raj(body, p) if model == "raj" else mp.g2392(body, p))
    assert len(out) >= 2, muscle
    return out


def path_text(pts):
    return ";".join(f"{b}:{fmt(p[0])} {fmt(p[1])} {fmt(p[2])}" for b, p in pts)


def neutral_length(pts):
    """Length of a mapped path in our frames with every joint at 0 (segments placed unscaled)."""
    origin = {"pelvis": sub((0, 0, 0), H_OURS), "femur": (0, 0, 0), "tibia": K_OURS,
              "patella": add(K_OURS, P_OURS), "foot": add(K_OURS, A_OURS)}
    w = [add(origin[b], p) for b, p in pts]
    return sum(norm(sub(w[i + 1], w[i])) for i in range(len(w) - 1))


def wraps(ref, model, muscle):
    if model != "raj":
        return "none"
    w = ref.rm[muscle]["wraps"].strip()
    return w if w else "none"


def header_frames(mp):
    kf = mul(mp.K_raj, mp.s_f)
    at = mul(sub(mp.A_raj, mp.K_tib_raj), mp.s_t)
    kg = mul(mp.K_g, mp.s_fg)
    return [
        "# Frames (right leg; x anterior, y superior, z right, as OpenSim), m, UNSCALED: the C++",
        "# builder scales each point with its segment. Our frames are those of rigid/LowerLimb.cpp",
        f"# (Lenhart 2015): hip centre in the pelvis H = ({fmt(H_OURS[0])}, {fmt(H_OURS[1])}, "
        f"{fmt(H_OURS[2])}); femur origin at the hip, knee centre K = ({fmt(K_OURS[0])}, "
        f"{fmt(K_OURS[1])}, {fmt(K_OURS[2])});",
        f"# tibia origin at the knee centre (femur axes at extension), ankle A = ({fmt(A_OURS[0])}, "
        f"{fmt(A_OURS[1])}, {fmt(A_OURS[2])}); patella origin at P = ({fmt(P_OURS[0])}, "
        f"{fmt(P_OURS[1])}, {fmt(P_OURS[2])}) from the knee",
        "# (femur axes); foot origin at the ankle centre, tibia axes at neutral. Toe points are put",
        "# on the foot (MTP frozen at 0).",
        "# Rajagopal point p -> ours: pelvis H + (p - H_raj), H_raj = hip_r in pelvis "
        f"({fmt(mp.H_raj[0])}, {fmt(mp.H_raj[1])}, {fmt(mp.H_raj[2])})",
        f"#   (hip-relative, so hip moment arms are kept); femur p * s_f, s_f = |K|/|K_raj| = "
        f"{mp.s_f:.6f}, K_raj = ({fmt(mp.K_raj[0])}, {fmt(mp.K_raj[1])}, {fmt(mp.K_raj[2])});",
        f"#   tibia (p - K_tib_raj) * s_t, K_tib_raj = ({fmt(mp.K_tib_raj[0])}, "
        f"{fmt(mp.K_tib_raj[1])}, {fmt(mp.K_tib_raj[2])}), s_t = |A|/|A_raj - K_tib_raj| = "
        f"{mp.s_t:.6f}, A_raj = ({fmt(mp.A_raj[0])}, {fmt(mp.A_raj[1])}, {fmt(mp.A_raj[2])});",
        "#   patella q -> (P_raj + Rz(r0) q) * s_f - P, with P_raj = "
        f"({fmt(mp.P_raj[0])}, {fmt(mp.P_raj[1])}, {fmt(mp.P_raj[2])}) and r0 = "
        f"{mp.pat_rot0:.5f} rad the Rajagopal patellofemoral",
        "#   translations and rotation at knee 0 (rajagopal2016_joints.csv; the patellofemoral and "
        "walker-knee femur points are the same point),",
        "#   so each patella point keeps its place relative to the knee centre, scaled like the femur;"
        " the small r0 is applied (not dropped);",
        f"#   calcn c -> S + c, toes t -> S + M + t, S = subtalar in talus ({fmt(mp.S_raj[0])}, "
        f"{fmt(mp.S_raj[1])}, {fmt(mp.S_raj[2])}), M = mtp in calcn ({fmt(mp.M_raj[0])}, "
        f"{fmt(mp.M_raj[1])}, {fmt(mp.M_raj[2])}), not scaled.",
        "#   At zero angle the ankle, subtalar and mtp child frames have the orientation of their "
        "parent frames (rajagopal2016_joints.csv),",
        "#   so talus, calcn and toes axes are the tibia's at neutral: the foot offsets are pure "
        "translations.",
        "# gait2392 point p -> ours: pelvis H + (p - H_g), H_g = "
        f"({fmt(mp.H_g[0])}, {fmt(mp.H_g[1])}, {fmt(mp.H_g[2])}); femur p * |K|/|K_g| = "
        f"{mp.s_fg:.6f}, K_g = ({mp.K_g[0]:.5f}, {mp.K_g[1]:.5f}, 0) the",
        "#   tibia origin at knee 0 (SimmSpline of the knee_r translation knots); tibia p * |A|/0.43 "
        f"= {mp.s_tg:.6f} (the gait2392 tibia origin is the knee centre);",
        f"#   calcn/toes as Rajagopal with gait2392's own offsets, S = ({fmt(mp.S_g[0])}, "
        f"{fmt(mp.S_g[1])}, {fmt(mp.S_g[2])}), M = ({fmt(mp.M_g[0])}, {fmt(mp.M_g[1])}, "
        f"{fmt(mp.M_g[2])}) (same values).",
        "# Residuals of the uniform scalings: the Rajagopal knee centre lands "
        f"{1e3 * norm(sub(kf, K_OURS)):.1f} mm from K, its ankle centre "
        f"{1e3 * norm(sub(at, A_OURS)):.1f} mm from A,",
        f"#   the gait2392 knee centre {1e3 * norm(sub(kg, K_OURS)):.1f} mm from K (the lengths "
        "match, the directions differ slightly); points near a joint inherit this offset.",
    ]


def cmd_sets(ref, out_dir):
    leg = RajagopalLeg(ref)
    mp = Mapping(ref)
    os.makedirs(os.path.join(out_dir, "data", "muscles"), exist_ok=True)
    rep = []

    # ---- Set A
    rows = []
    seen = set()
    for name, pcsa, lopt_mm, fmax, na in read_set_a(ref.lit):  # in the table's order
        ours, model, src = SET_A[name]
        assert ours not in seen
        seen.add(ours)
        assert abs(fmax - pcsa * SIGMA_A) < 1.0, (name, fmax, pcsa * SIGMA_A)
        pts = map_path(ref, mp, model, src)
        source = ("Rajagopal2016:" if model == "raj" else "gait2392:") + src
        rows.append([ours, fmt(pcsa), fmt(lopt_mm / 1000.0), fmt(fmax), fmt(na), source,
                     wraps(ref, model, src), path_text(pts)])
        rep.append(("A", ours, source, len(pts), neutral_length(pts), lopt_mm / 1000.0))
    assert len(rows) == 40 and len(seen) == len(SET_A)
    odd = [f"{n} {L / l:.2f}" for s_, n, src, k, L, l in rep if not 0.8 <= L / l <= 1.25]
    odd_lines = []
    while odd:
        odd_lines.append("#   " + ", ".join(odd[:6]) + ("," if len(odd) > 6 else "."))
        odd = odd[6:]
    path_a = os.path.join(out_dir, "data", "muscles", "soni2006_set_a.csv")
    with open(path_a, "w", newline="") as fh:
        for l in [
            "# Muscle set A: the 40 lower-extremity Hill bars of Soni et al. 2006 (SAE; Table A.1),",
            "# transcribed in the shared reference literature.md §1 'Muscle set A'. sigma_max = 70 "
            "N/cm^2 (F_max = PCSA x 70, as printed: rounded down);",
            "# standing_activation = N_a, quiet-standing level (Kuo & Zajac 1993, via Soni). l_opt_m is"
            " Soni's L_opt, the optimal length of the whole Hill bar",
            "# (no separate tendon), from Delp. Soni's own origins/insertions (White, Yack & Winter "
            "1989) are not published: the paths here are those",
            "# of the matching right-leg muscles of Rajagopal et al. 2016 (IEEE TBME 63:2068; numbers "
            "extracted from opensim-models @ 20a888b9,",
            "# Models/Rajagopal, whose .osim states no licence: cite Rajagopal 2016) and, for four "
            "muscles Rajagopal lacks, of gait2392 (Delp 1990;",
            "# opensim-models @ 20a888b9 Models/Gait2392_Simbody, CC BY 3.0). Source files: "
            "rajagopal2016_musclepaths.csv, _muscles.csv, _joints.csv,",
            "# gait2392_musclepaths.csv, _joints.csv of the shared reference data/opensim/.",
            "# Columns: name; pcsa_cm2; l_opt_m (m); f_max_N (N); standing_activation (0..1); "
            "path_source (model:muscle); wrap = the Rajagopal",
            "# wrap objects of that muscle, which this straight-segment path LACKS ('none' if it has "
            "none; gait2392 has no wrap objects);",
            "# path = origin;via points...;insertion, each 'body:x y z' (m) with body in pelvis, "
            "femur, tibia, patella, foot.",
            "# Substitutions: adductor brevis 1 and 2 both take the single Rajagopal addbrev path "
            "(Rajagopal has one adductor brevis);",
            "#   adductor magnus 1, 2, 3 -> addmagProx, addmagMid, addmagIsch; addmagIsch is USED and"
            " addmagDist left out: Soni's L_opt of adductor",
            "#   magnus 3 (320 mm, from Delp) needs a path to the adductor tubercle: gait2392's add_mag3"
            " (Delp) ends there, and the neutral path",
            "#   here is 0.31 m for addmagIsch against 0.20 m for addmagDist (a 320 mm bar on a 0.20 m "
            "path would sit at 0.63 L_opt). Delp's add_mag1-3",
            "#   are 0.11, 0.18, 0.32 m long in these frames (Soni: 0.097, 0.154, 0.320);",
            "#   gluteus maximus (one line in Soni 2006) -> glmax2, the middle of Rajagopal's three "
            "portions (Soni 2007 adds gluteus maximus 2-3);",
            "#   gluteus medius 1-3 -> glmed1-3, minimus 1-3 -> glmin1-3, the others 1:1 by anatomy.",
            "#   Not in Rajagopal, from gait2392: pectineus <- pect_r; obturator internus <- gem_r "
            "(the gemelli share the obturator internus tendon,",
            "#   same line of action); obturator externus <- quad_fem_r (quadratus femoris: both pass "
            "from the inferior pelvis below and behind the",
            "#   femoral neck to the posterior proximal femur, external rotators; gait2392 has no "
            "obturator externus); peroneus tertius <- per_tert_r. All four are plain PathPoints",
            "#   (no ConditionalPathPoint or MovingPathPoint among the points used: nothing had to be "
            "evaluated at a knee angle). Rajagopal has a",
            "#   PECT_at_femshaft_r wrap cylinder but no pectineus muscle; the gait2392 pectineus has "
            "no wrap.",
            *header_frames(mp),
            "# Check for the Hill bars: path length at neutral (all joints 0, unscaled frames) / "
            "l_opt_m lies outside 0.8..1.25 for:",
            *odd_lines,
            "#   The tensor fasciae latae path runs down the iliotibial band to the tibia (Rajagopal),"
            " while Soni's 145 mm can only be the muscle",
            "#   belly: its tract part must be treated as tendon (or the bar shortened) before use.",
            "# Generated by tools/make_muscle_sets.py sets (do not edit by hand).",
        ]:
            fh.write(l + "\n")
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["name", "pcsa_cm2", "l_opt_m", "f_max_N", "standing_activation",
                    "path_source", "wrap", "path"])
        for r in rows:
            assert not any("," in c or '"' in c for c in r), r
            w.writerow(r)

    # ---- Set B
    rows = []
    for name, pcsa, fmax in read_set_b(ref.lit):
        ours, src = SET_B[name]
        assert abs(fmax - pcsa * SIGMA_B) < 1e-9, (name, fmax)
        m = ref.rm[src]
        pts = map_path(ref, mp, "raj", src)
        pen = math.degrees(float(m["pennation_angle_rad"]))
        # The musculotendon length in Rajagopal's own frames with every coordinate at 0: the
        # builder scales l_opt and l_tendon_slack by our path length over this one, as OpenSim's
        # scaling keeps the fibre's operating point.
        source_length = leg.length(ref.rp[src], {})
        rows.append([ours, fmt(pcsa), fmt(fmax), fmt(float(m["optimal_fiber_length_m"])),
                     f"{float(m['tendon_slack_length_m']):.6f}", f"{pen:.3f}",
                     f"{source_length:.6f}", "Rajagopal2016:" + src, wraps(ref, "raj", src),
                     path_text(pts)])
        rep.append(("B", ours, src, len(pts), neutral_length(pts),
                    float(m["optimal_fiber_length_m"]) + float(m["tendon_slack_length_m"])))
    assert len({r[0] for r in rows}) == 22
    path_b = os.path.join(out_dir, "data", "muscles", "mo2018_set_b.csv")
    with open(path_b, "w", newline="") as fh:
        for l in [
            "# Muscle set B: the 22 muscles of Mo et al. 2018 (Ann Biomed Eng; Table 3), transcribed "
            "in the shared reference literature.md §1",
            "# 'Muscle set B' (the paper's 'vastus rectus' and 'biceps brachii' rows are rectus "
            "femoris and biceps femoris). f_max_N = PCSA x 0.5 MPa as",
            "# the table. Mo's values equal the gait2392 (Delp 1990) max_isometric_force of the same "
            "muscles, doubled into mm^2, except tibialis",
            "# posterior: Mo 1558 N (= its gastrocnemius medialis) against gait2392 tib_post_r 1588 N;"
            " kept as the table.",
            "# From the Rajagopal et al. 2016 right-leg muscle named in path_source (IEEE TBME 63:2068;"
            " numbers extracted from opensim-models",
            "# @ 20a888b9 Models/Rajagopal, whose .osim states no licence: cite Rajagopal 2016; files "
            "rajagopal2016_muscles.csv, _musclepaths.csv,",
            "# _joints.csv of the shared reference data/opensim/): l_opt_m = optimal fibre length (m),"
            " l_tendon_slack_m (m), pennation_deg at",
            "# optimal fibre length (deg), the path. These are Rajagopal's generic-model values, "
            "unscaled, for a model with a tendon in series.",
            "# Substitution: Mo's single adductor magnus takes addmagMid, the central line of "
            "Rajagopal's adductor portions (the centroid of the",
            "#   addmagProx/Mid/Dist origins and insertions lies 2 and 7 mm from addmagMid's); Mo's "
            "1212 N is the sum of gait2392's add_mag1-3,",
            "#   Rajagopal has 4 x 597 N. The rest map 1:1 by anatomy. Without its wrap the addmagMid"
            " path (0.13 m here) is much shorter than",
            "#   l_opt + l_tendon_slack (0.18 m); see the tool's report for every muscle.",
            "# Columns: name; pcsa_mm2; f_max_N (N); l_opt_m; l_tendon_slack_m; pennation_deg; "
            "source_path_length_m = the path's straight-segment length in",
            "#   Rajagopal's own frames with all coordinates at 0 (the builder scales l_opt and "
            "l_tendon_slack by our neutral length over it);",
            "#   path_source (model:muscle); wrap = the Rajagopal wrap",
            "# objects of that muscle, which this straight-segment path LACKS ('none' if none); path "
            "= origin;via points...;insertion, each",
            "# 'body:x y z' (m), body in pelvis, femur, tibia, patella, foot.",
            *header_frames(mp),
            "# Generated by tools/make_muscle_sets.py sets (do not edit by hand).",
        ]:
            fh.write(l + "\n")
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["name", "pcsa_mm2", "f_max_N", "l_opt_m", "l_tendon_slack_m", "pennation_deg",
                    "source_path_length_m", "path_source", "wrap", "path"])
        for r in rows:
            assert not any("," in c or '"' in c for c in r), r
            w.writerow(r)

    print(f"wrote {os.path.relpath(path_a, out_dir)}, {os.path.relpath(path_b, out_dir)}",
          file=sys.stderr)
    print("set muscle source points neutral_length_m reference_length_m ratio "
          "(A: Soni L_opt; B: Rajagopal l_opt + l_ts)", file=sys.stderr)
    for s, n, src, k, L, ref_len in rep:
        print(f"{s} {n} {src} {k} {L:.4f} {ref_len:.4f} {L / ref_len:.2f}", file=sys.stderr)


# ------------------------------------------------------------------------------------------------
# Rajagopal 2016 kinematics in its own frames: every point expressed in the pelvis frame.
class RajagopalLeg:
    def __init__(self, ref):
        j = ref.rj
        self.hip, self.knee, self.pf = j["hip_r"], j["walker_knee_r"], j["patellofemoral_r"]
        self.ankle, self.subt, self.mtp = j["ankle_r"], j["subtalar_r"], j["mtp_r"]
        assert self.ankle["type"] == "PinJoint" and self.subt["type"] == "PinJoint"
        assert self.mtp["type"] == "PinJoint"
        coords = [a[2] for a in self.knee["axes"] if a[2]]
        assert set(coords) == {"knee_angle_r"}, coords
        assert {a[2] for a in self.pf["axes"] if a[2]} == {"knee_angle_r_beta"}
        con = [l for l in open(os.path.join(ref.dir, "rajagopal2016_otherforces.txt"))
               if "patellofemoral_knee_angle_r_con" in l]
        assert len(con) == 1 and all(t in con[0].split() for t in (
            "independent_coordinate_names=knee_angle_r",
            "dependent_coordinate_name=knee_angle_r_beta", "scale_factor=1")), con

    @staticmethod
    def custom(joint, q):
        """X_FM of an OpenSim CustomJoint: R = R1 R2 R3 (body-fixed, Simbody FunctionBased
        mobilizer), p = sum of translations along their axes in F."""
        R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        p = (0.0, 0.0, 0.0)
        for name, ax, coord, fn in joint["axes"]:
            v = fn(q.get(coord, 0.0)) if coord else fn(0.0)
            if name.startswith("rotation"):
                R = matmul(R, axis_angle(ax, v))
            else:
                p = add(p, mul(ax, v / norm(ax)))
        return R, p

    @staticmethod
    def through(joint, R_FM, p_FM, point):
        """Child-body point -> parent-body coordinates through the joint's offset frames."""
        R_PF, R_BM = body_xyz(joint["p_ori"]), body_xyz(joint["c_ori"])
        in_M = matvec(transpose(R_BM), sub(point, joint["c_off"]))
        return add(joint["p_off"], matvec(R_PF, add(p_FM, matvec(R_FM, in_M))))

    def pin(self, joint, angle, point):
        return self.through(joint, axis_angle((0, 0, 1), angle), (0, 0, 0), point)

    def to_pelvis(self, body, p, q):
        if body == "pelvis":
            return p
        if body in ("calcn_r", "toes_r", "talus_r"):
            if body == "toes_r":
                p = self.pin(self.mtp, q.get("mtp_angle_r", 0.0), p)
                body = "calcn_r"
            if body == "calcn_r":
                p = self.pin(self.subt, q.get("subtalar_angle_r", 0.0), p)
            p = self.pin(self.ankle, q.get("ankle_angle_r", 0.0), p)
            body = "tibia_r"
        if body == "tibia_r":
            R, t = self.custom(self.knee, q)
            p = self.through(self.knee, R, t, p)
            body = "femur_r"
        if body == "patella_r":
            qq = dict(q)
            qq["knee_angle_r_beta"] = q.get("knee_angle_r", 0.0)
            R, t = self.custom(self.pf, qq)
            p = self.through(self.pf, R, t, p)
            body = "femur_r"
        if body == "femur_r":
            R, t = self.custom(self.hip, q)
            return self.through(self.hip, R, t, p)
        raise ValueError(body)

    def length(self, pts, q):
        w = [self.to_pelvis(body, p, q) for kind, body, p, cond in pts]
        return sum(norm(sub(w[i + 1], w[i])) for i in range(len(w) - 1))


MOMENT_CASES = [
    # (muscles, coordinate, angles in deg, what)
    (["vaslat_r", "vasmed_r", "vasint_r", "recfem_r"], "knee_angle_r", [0, 15, 30, 45]),
    (["soleus_r", "gasmed_r", "gaslat_r"], "ankle_angle_r", [-20, -10, 0, 10]),
    (["glmed1_r", "glmed2_r", "glmed3_r"], "hip_adduction_r", [-10, 0, 10]),
]
OUR_NAME = {v[2]: v[0] for v in SET_A.values() if v[1] == "raj"}


def cmd_moment_arms(ref, out_dir):
    leg = RajagopalLeg(ref)
    dq = 1e-4
    rows = []
    for muscles, coord, angles in MOMENT_CASES:
        for m in muscles:
            pts = ref.rp[m]
            assert all(k == "PathPoint" for k, *_ in pts), m
            for deg in angles:
                q0 = math.radians(deg)
                L = leg.length(pts, {coord: q0})
                lp = leg.length(pts, {coord: q0 + dq})
                lm = leg.length(pts, {coord: q0 - dq})
                r = -(lp - lm) / (2 * dq)
                rows.append([m, OUR_NAME[m], coord, str(deg), f"{L:.6f}", f"{r:.6f}"])
    os.makedirs(os.path.join(out_dir, "tests", "validation", "data"), exist_ok=True)
    path = os.path.join(out_dir, "tests", "validation", "data", "rajagopal2016_moment_arms.csv")
    with open(path, "w", newline="") as fh:
        for l in [
            "# Reference muscle moment arms of the Rajagopal et al. 2016 right leg (IEEE TBME 63:2068),"
            " computed in its ORIGINAL frames and joint",
            "# kinematics (not ours), as an independent check of the mapping in "
            "data/muscles/*.csv. Source numbers: rajagopal2016_joints.csv,",
            "# _musclepaths.csv, _otherforces.txt of the shared reference data/opensim/ (extracted "
            "from opensim-models @ 20a888b9 Models/Rajagopal;",
            "# the .osim states no licence: cite Rajagopal 2016). Joint offsets there are rounded to "
            "0.1 mm and spline knots to 4-5 decimals;",
            "# with the unrounded values of Rajagopal2016.osim every moment arm below changes by less "
            "than 0.05 mm (checked once, by hand).",
            "# Path length L = sum of straight segments between the path points, WITHOUT the wrap "
            "objects (our model has no wrapping yet), so",
            "# these are not OpenSim's own moment arms where a wrap cylinder is active (e.g. "
            "KnExt_at_fem_r on the quadriceps, the gastrocnemius wraps).",
            "# Moment arm r = -dL/dq by central differences, dq = 1e-4 rad. Sign: r > 0 means the "
            "muscle's tension makes a positive moment about",
            "# the coordinate. Coordinates (OpenSim, right leg): knee_angle_r, flexion positive "
            "(so knee extensors have r < 0); ankle_angle_r,",
            "# dorsiflexion positive (plantarflexors r < 0); hip_adduction_r, adduction positive "
            "(abductors r < 0, the abduction moment arm is -r).",
            "# All other coordinates at 0 (hip flexion, adduction, rotation; knee; ankle; subtalar; "
            "mtp). Kinematics: hip_r CustomJoint",
            "# R = Rz(flexion) Rx(adduction) Ry(rotation) (body-fixed, Simbody FunctionBased "
            "mobilizer); walker_knee_r: the joint frames'",
            "# orientation (-1.6416, 1.4462, 1.5708) body-fixed XYZ (its x axis is (0, -0.071, "
            "-0.998) in the femur: flexion about -z),",
            "# R = Rx(q) Rz(f2(q)) Ry(f3(q)), translations f4(q) along y and f5(q) along z of"
            " the femur-side joint frame; patellofemoral_r:",
            "# patella translation (fx(q), fy(q), 0.00275) and rotation fr(q) about z in femur axes"
            " from the knee centre, q = knee_angle_r",
            "# (CoordinateCouplerConstraint, factor 1); ankle_r PinJoint about the z axis of its frame"
            " (orientation 0.1759, -0.1052, 0.0187).",
            "# f2..f5, fx, fy, fr are OpenSim SimmSplines: the "
            "Forsythe-Malcolm-Moler cubic spline",
            "# (end third derivatives from divided differences, not a natural spline), linear "
            "outside the knots (knee at 0 - dq uses the end slope).",
            "# Columns: muscle (Rajagopal), name (ours), coordinate, angle_deg, "
            "path_length_m (at that angle), moment_arm_m.",
            "# Generated by tools/make_muscle_sets.py moment-arms (do not edit by hand).",
        ]:
            fh.write(l + "\n")
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["muscle", "name", "coordinate", "angle_deg", "path_length_m", "moment_arm_m"])
        w.writerows(rows)
    print(f"wrote {os.path.relpath(path, out_dir)}", file=sys.stderr)
    for r in rows:
        print(" ".join(r), file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("command", choices=["sets", "moment-arms", "all"])
    ap.add_argument("ref", nargs="?", default=os.path.join(os.path.dirname(REPO), "shared",
                                                           "reference"),
                    help="shared reference folder (literature.md, data/opensim/)")
    ap.add_argument("--out-dir", default=REPO, help="root the output paths are relative to")
    a = ap.parse_args()
    ref = Ref(a.ref)
    if a.command in ("sets", "all"):
        cmd_sets(ref, a.out_dir)
    if a.command in ("moment-arms", "all"):
        cmd_moment_arms(ref, a.out_dir)


if __name__ == "__main__":
    main()
