#!/usr/bin/python3
"""Generate BOWConnect's own benchmark maps and their default problems.

    /usr/bin/python3 maps/generate_maps.py            # (re)write everything beside this file
    /usr/bin/python3 maps/generate_maps.py --check    # only check the files already there
    /usr/bin/python3 maps/generate_maps.py --only bugtrap office --out /tmp/maps

Needs Debian's python3 and python3-numpy, nothing else. Deterministic: the random maps
(forest, quad-1, quad-3) use numpy's legacy RandomState with fixed seeds, and the output is
byte-identical from run to run.

Writes, per map NAME: NAME.map.json (vector map, docs/FORMATS.md), NAME.problem.json (its
default problem, "map": "NAME.map.json"), meshes/*.stl|*.obj (closed triangle meshes used by
3-D maps), problems.json (the problem set, every default problem with the models that fit)
and README.md (one section per map, with the numbers computed here).

Every problem is checked before anything is written (and again by --check):
  * polygons are simple, meshes are closed and consistently oriented;
  * start and goal are inside the bounds with exact clearance >= robot_radius + 0.1 m
    (analytic signed distances; cross-checked against shared/tools/verify_traj.py's
    VectorWorld on the start, the goal and random points when ../shared is present);
  * a grid search (8-connected in 2-D at 0.05 m, 26-connected in 3-D at 0.1 m) over nodes
    with clearance >= robot_radius + 0.05 m, whose every edge is provably collision-free
    (c(a) + c(b) - |ab| >= 2 r), connects start to goal;
  * in 2-D, a forward-only hybrid-A* search with the bicycle's minimum turning radius
    (problem limits applied) finds a path, so the map also fits the bicycle.
Any failure stops the script with a non-zero exit status and writes nothing.
"""
import argparse, filecmp, heapq, importlib.util, json, math, os, pathlib, shutil, sys, tempfile
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
SHARED_VERIFY = HERE.parent.parent / "shared" / "tools" / "verify_traj.py"

START_GOAL_MARGIN = 0.1     # start/goal clearance >= r + this
SEARCH_MARGIN = 0.05        # grid nodes need clearance >= r + this
GRID_RES = {2: 0.05, 3: 0.1}
BICYCLE_DEFAULTS = dict(wheelbase=0.69, delta_max=0.6981)

# ---------------------------------------------------------------------------------------
# exact signed distances (negative inside), vectorised over points P of shape (N, d)
# ---------------------------------------------------------------------------------------

def sd_box(P, lo, hi):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    c, h = (lo + hi) / 2, (hi - lo) / 2
    q = np.abs(P - c) - h
    return np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0)


def sd_ball(P, c, rad):
    return np.linalg.norm(P - np.asarray(c, float), axis=1) - float(rad)


def sd_polygon(P, pts):
    pts = np.asarray(pts, float)
    x, y = P[:, 0], P[:, 1]
    best = np.full(len(P), np.inf)
    inside = np.zeros(len(P), bool)
    for i in range(len(pts)):
        a, b = pts[i], pts[(i + 1) % len(pts)]
        ab = b - a
        t = np.clip(((P - a) @ ab) / max(ab @ ab, 1e-18), 0, 1)
        best = np.minimum(best, np.linalg.norm(P - (a + t[:, None] * ab), axis=1))
        cross = (a[1] > y) != (b[1] > y)
        xi = a[0] + (y - a[1]) * ab[0] / (ab[1] or 1e-18)
        inside ^= cross & (x < xi)
    return np.where(inside, -best, best)


RAY_DIR = np.array([0.5773502691, 0.5773502692, 0.5773502693])   # as verify_traj.py


def sd_mesh(P, T):
    """Signed distance to a closed triangle mesh T (n, 3, 3): unsigned distance to the
    triangles, negative when a ray along RAY_DIR crosses the surface an odd number of times."""
    d = np.full(len(P), np.inf)
    hits = np.zeros(len(P), int)
    for a, b, c in T:
        ab, ac = b - a, c - a
        n = np.cross(ab, ac); nn = n @ n
        ap = P - a
        t = (ap @ n) / nn
        q = P - t[:, None] * n
        ins = ((np.cross(b - a, q - a) @ n >= 0) & (np.cross(c - b, q - b) @ n >= 0)
               & (np.cross(a - c, q - c) @ n >= 0))
        d = np.minimum(d, np.where(ins, np.abs(t) * math.sqrt(nn), np.inf))
        for u, v in ((a, b), (b, c), (c, a)):
            e = v - u
            s = np.clip(((P - u) @ e) / (e @ e), 0, 1)
            d = np.minimum(d, np.linalg.norm(P - (u + s[:, None] * e), axis=1))
        h = np.cross(RAY_DIR, ac); det = ab @ h
        if abs(det) > 1e-14:
            inv = 1.0 / det
            uu = (ap @ h) * inv
            qq = np.cross(ap, ab)
            vv = (qq @ RAY_DIR) * inv
            tt = (qq @ ac) * inv
            hits += (uu >= 0) & (vv >= 0) & (uu + vv <= 1) & (tt > 0)
    return np.where(hits % 2 == 1, -d, d)


def sd_bounds(P, lo, hi):
    return np.minimum((P - np.asarray(lo, float)).min(axis=1), (np.asarray(hi, float) - P).min(axis=1))


class World:
    """The exact geometry of a vector map (the same semantics as verify_traj.VectorWorld)."""

    def __init__(self, m, base):
        self.dim = int(m.get("dimension", 2))
        self.lo = np.array(m["bounds"]["min"], float)
        self.hi = np.array(m["bounds"]["max"], float)
        self.obs = []
        for o in m["obstacles"]:
            if o["type"] == "mesh":
                T = load_mesh(pathlib.Path(base) / o["path"])
                o = dict(o, tris=T, bbox=(T.reshape(-1, 3).min(0), T.reshape(-1, 3).max(0)))
            self.obs.append(o)
        if m.get("occupancy"):
            raise ValueError("maps combined with an occupancy image are not generated here")

    def sd_obstacle(self, o, P):
        t = o["type"]
        if t in ("rect", "box"): return sd_box(P, o["min"], o["max"])
        if t in ("circle", "sphere"): return sd_ball(P, o["center"], o["radius"])
        if t == "polygon": return sd_polygon(P, o["points"])
        if t == "mesh": return sd_mesh(P, o["tris"])
        raise ValueError(f"unknown obstacle type {t!r}")

    def clearance(self, P, cap=None):
        """Signed distance to the nearest obstacle or the bounds. With cap, values above
        cap may be replaced by any lower bound that is still >= cap (used on grids)."""
        P = np.atleast_2d(np.asarray(P, float))[:, : self.dim]
        d = sd_bounds(P, self.lo, self.hi)
        for o in self.obs:
            if cap is not None and o["type"] == "mesh":
                lo, hi = o["bbox"]
                bb = sd_box(P, lo, hi)                      # a lower bound of the mesh distance
                near = bb < cap
                dd = np.maximum(bb, cap)
                if near.any(): dd[near] = sd_mesh(P[near], o["tris"])
                d = np.minimum(d, dd)
            else:
                d = np.minimum(d, self.sd_obstacle(o, P))
        return d


def load_mesh(path):
    path = pathlib.Path(path)
    text = path.read_text()
    if path.suffix.lower() == ".obj":
        verts, tris = [], []
        for line in text.splitlines():
            t = line.split()
            if not t: continue
            if t[0] == "v": verts.append([float(x) for x in t[1:4]])
            elif t[0] == "f":
                idx = [int(x.split("/")[0]) - 1 for x in t[1:]]
                for j in range(1, len(idx) - 1): tris.append([verts[idx[0]], verts[idx[j]], verts[idx[j + 1]]])
        return np.array(tris, float)
    vs = [list(map(float, l.split()[1:4])) for l in text.splitlines() if l.strip().startswith("vertex")]
    return np.array(vs, float).reshape(-1, 3, 3)


# ---------------------------------------------------------------------------------------
# small helpers for building maps
# ---------------------------------------------------------------------------------------

def R(v, nd=4):
    """Round for JSON (and turn -0.0 into 0.0)."""
    if isinstance(v, (list, tuple, np.ndarray)): return [R(x, nd) for x in v]
    x = round(float(v), nd)
    return 0.0 if x == 0 else x


def rect(lo, hi): return {"type": "rect", "min": R(lo), "max": R(hi)}
def box(lo, hi): return {"type": "box", "min": R(lo), "max": R(hi)}
def circle(c, r): return {"type": "circle", "center": R(c), "radius": R(r)}
def sphere(c, r): return {"type": "sphere", "center": R(c), "radius": R(r)}
def polygon(pts): return {"type": "polygon", "points": R(pts)}


def place(pts, angle=0.0, offset=(0, 0), scale=1.0):
    """Rotate (radians, about the origin), scale and translate a 2-D point list."""
    c, s = math.cos(angle), math.sin(angle)
    return [[offset[0] + scale * (c * x - s * y), offset[1] + scale * (s * x + c * y)] for x, y in pts]


def star(n, r_out, r_in, phase=math.pi / 2):
    return [[(r_out if k % 2 == 0 else r_in) * math.cos(phase + k * math.pi / n),
             (r_out if k % 2 == 0 else r_in) * math.sin(phase + k * math.pi / n)] for k in range(2 * n)]


def wall_segments(axis, at, a0, a1, doors=(), t=0.15):
    """A straight wall of thickness t centred on x=at (axis 'x': the wall runs along y)
    or y=at (axis 'y': runs along x), from a0 to a1, with door gaps [(centre, width), ...]."""
    segs, cur = [], a0
    for c, w in sorted(doors):
        lo, hi = c - w / 2, c + w / 2
        assert a0 < lo < hi < a1, (axis, at, c, w)
        if lo > cur + 1e-9: segs.append((cur, lo))
        cur = hi
    if a1 > cur + 1e-9: segs.append((cur, a1))
    out = []
    for s0, s1 in segs:
        if axis == "y": out.append(rect([s0, at - t / 2], [s1, at + t / 2]))
        else: out.append(rect([at - t / 2, s0], [at + t / 2, s1]))
    return out


def prism_mesh(profile, cap_tris, e0, e1, to_world):
    """Closed triangle mesh of a 2-D profile (simple polygon, vertices in order) extruded
    from e0 to e1; cap_tris triangulates the profile (vertex indices); to_world(u, v, w)
    maps profile coordinates (u, v) and extrusion coordinate w to the world. The faces are
    oriented outwards (checked by the signed volume)."""
    n = len(profile)
    V = [to_world(u, v, e0) for u, v in profile] + [to_world(u, v, e1) for u, v in profile]
    F = []
    for a, b, c in cap_tris:
        F.append((a + n, b + n, c + n)); F.append((c, b, a))
    for i in range(n):
        j = (i + 1) % n
        F.append((i, j, j + n)); F.append((i, j + n, i + n))
    V = np.array(V, float)
    vol = sum(np.dot(V[a], np.cross(V[b], V[c])) for a, b, c in F) / 6
    if vol < 0: F = [(c, b, a) for a, b, c in F]
    return V, F


def check_mesh(V, F, name):
    """Closed and consistently oriented: every directed edge appears once, with its reverse."""
    edges = {}
    for f in F:
        for k in range(3):
            e = (f[k], f[(k + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    for (a, b), cnt in edges.items():
        if cnt != 1 or edges.get((b, a)) != 1:
            raise SystemExit(f"mesh {name}: edge {a}-{b} is not shared by exactly two faces with opposite orientation")
    vol = sum(np.dot(V[a], np.cross(V[b], V[c])) for a, b, c in F) / 6
    if vol <= 0: raise SystemExit(f"mesh {name}: faces are not oriented outwards (volume {vol})")
    areas = [np.linalg.norm(np.cross(V[b] - V[a], V[c] - V[a])) for a, b, c in F]
    if min(areas) <= 1e-12: raise SystemExit(f"mesh {name}: degenerate triangle")
    return vol


def stl_text(V, F, name):
    out = [f"solid {name}"]
    for a, b, c in F:
        n = np.cross(V[b] - V[a], V[c] - V[a]); n = n / np.linalg.norm(n)
        out.append("  facet normal " + " ".join(f"{R(x, 6):.10g}" for x in n))
        out.append("    outer loop")
        for k in (a, b, c): out.append("      vertex " + " ".join(f"{R(x, 6):.10g}" for x in V[k]))
        out.append("    endloop")
        out.append("  endfacet")
    out.append(f"endsolid {name}")
    return "\n".join(out) + "\n"


def obj_text(V, F, name):
    out = [f"# {name}: closed triangle mesh, metres, world frame (BOWConnect maps/generate_maps.py)", f"o {name}"]
    out += ["v " + " ".join(f"{R(x, 6):.10g}" for x in v) for v in V]
    out += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in F]
    return "\n".join(out) + "\n"


def poisson_place(rng, n, lo, hi, draw, gap, keep_out, max_tries=200000):
    """Place n discs inside [lo, hi] (discs fully inside), surfaces at least gap apart and at
    least keep_out[i][1] from the points keep_out[i][0]. draw() returns (radius, payload) for
    each try; returns [(centre, radius, payload), ...] of the placed ones."""
    placed = []
    tries = 0
    while len(placed) < n:
        tries += 1
        if tries > max_tries: raise SystemExit(f"could only place {len(placed)} of {n} obstacles")
        rad, payload = draw()
        c = np.array([rng.uniform(lo[0] + rad, hi[0] - rad), rng.uniform(lo[1] + rad, hi[1] - rad)])
        if any(np.linalg.norm(c - np.asarray(p[:2])) < d + rad for p, d in keep_out): continue
        if any(np.linalg.norm(c - q) < rad + rq + gap for q, rq, _ in placed): continue
        placed.append((c, rad, payload))
    return placed


# ---------------------------------------------------------------------------------------
# the maps
# ---------------------------------------------------------------------------------------
# Each builder returns a dict with the map ("map"), meshes to write ({relpath: text}),
# the default problem's fields and the README text.

def m_bugtrap():
    t = 0.5                                   # wall thickness
    # outer shell [5, 13] x [5, 15]; the mouth is a 2 m neck in the west wall that runs 3 m
    # into the trap, so the way out points away from the goal (east).
    obs = [
        rect([5, 5], [13, 5 + t]),                 # south wall
        rect([5, 15 - t], [13, 15]),               # north wall
        rect([13 - t, 5], [13, 15]),               # east (back) wall, facing the goal
        rect([5, 5], [5 + t, 9]),                  # west wall below the mouth
        rect([5, 11], [5 + t, 15]),                # west wall above the mouth
        rect([5, 8.6], [8, 9]),                    # neck, lower side
        rect([5, 11], [8, 11.4]),                  # neck, upper side
    ]
    return dict(
        map={"name": "bugtrap", "dimension": 2, "bounds": {"min": [0, 0], "max": [20, 20]}, "obstacles": obs,
             "description": "A C-shaped trap with a 2 m x 3 m inward neck opening west; the start is inside, the goal east of the closed back wall."},
        robot_radius=0.3, start=[10.5, 10.0, 0.0], goal=[17.5, 10.0], time_limit_s=5.0,
        summary="20 x 20 m. A rectangular trap (8 x 10 m outside, 0.5 m walls) whose only opening is a "
                "2 m wide, 3 m long neck in the west wall pointing inwards. The robot starts inside, "
                "facing the goal, which lies 4.5 m east of the closed back wall.",
        hard="The straight line to the goal ends at the back wall: a greedy or goal-biased search fills the "
             "trap first. The way out is a 2 m neck that points away from the goal, flanked by two dead-end "
             "pockets, and the robot has to turn around and travel away from the goal for about 6 m before it "
             "can go round the trap.")


def m_narrow_passage_1():
    r = 0.25
    gap = 1.75                                # 3.5 robot diameters
    gx = 14.0                                 # centre of the gap
    wy0, wy1 = 9.7, 10.3                      # a 0.6 m thick wall across the map
    obs = [rect([0, wy0], [gx - gap / 2, wy1]), rect([gx + gap / 2, wy0], [20, wy1])]
    return dict(
        map={"name": "narrow-passage-1", "dimension": 2, "bounds": {"min": [0, 0], "max": [20, 20]}, "obstacles": obs,
             "description": "A 0.6 m thick wall across the map with one 1.75 m gap (3.5 robot diameters) near the east side."},
        robot_radius=r, start=[3.0, 3.0, math.pi / 2], goal=[3.0, 17.0], time_limit_s=5.0,
        summary="20 x 20 m. One wall, 0.6 m thick, spans the whole width at y = 10 except for a single 1.75 m "
                "gap (3.5 robot diameters) centred at x = 14. Start and goal are on opposite sides of the wall, "
                "both 11 m west of the gap.",
        hard="The gap is 3.5 diameters wide (1.25 m of lateral play for the centre, 1.15 m with the search "
             "margin) and off the start-goal line, so uniform samples rarely land in it and the robot must "
             "drive 11 m sideways first; the 0.6 m wall makes it a short corridor the robot has to enter "
             "roughly straight.")


def m_narrow_passage_2():
    r = 0.1
    gap = 0.5                                 # 2.5 robot diameters
    t = 0.4
    W, H = 12.0, 10.0
    walls = [(2.5, 10.6), (5.0, 1.4), (7.5, 10.6)]     # (wall centre y, gap centre x): staggered
    obs = []
    for y, gxc in walls:
        obs += [rect([0, y - t / 2], [gxc - gap / 2, y + t / 2]), rect([gxc + gap / 2, y - t / 2], [W, y + t / 2])]
    return dict(
        map={"name": "narrow-passage-2", "dimension": 2, "bounds": {"min": [0, 0], "max": [W, H]}, "obstacles": obs,
             "description": "Three staggered 0.4 m walls, each with one 0.5 m gap (2.5 robot diameters), alternating east-west-east."},
        robot_radius=r, start=[1.0, 1.0, 0.0], goal=[1.0, 9.0], time_limit_s=20.0,
        limits={"bicycle": {"wheelbase": 0.5}},
        summary="12 x 10 m, robot radius 0.1 m. Three walls, 0.4 m thick, cross the map at y = 2.5, 5 and 7.5, "
                "each with a single 0.5 m gap (2.5 robot diameters); the gaps alternate between the east end "
                "(x = 10.6) and the west end (x = 1.4). The bicycle's wheelbase is 0.5 m here.",
        hard="Three narrow passages in series, each only 0.3 m wide for the robot's centre (0.2 m with the "
             "search margin) and 0.4 m long: the path zig-zags over about 40 m, and every passage must be "
             "entered nearly perpendicular from a 2.1 m channel, which is tight for a car-like robot.")


def m_forest():
    rng = np.random.RandomState(20240617)
    r = 0.25
    n = 70
    lo, hi = np.array([0.0, 0.0]), np.array([21.0, 21.0])
    start, goal = [1.0, 1.0, math.pi / 4], [20.0, 20.0]
    def draw():
        if rng.uniform() < 0.6:                            # a circle, radius 0.2-0.5
            rad = rng.uniform(0.2, 0.5)
            return rad, ("circle", rad)
        hx, hy = rng.uniform(0.2, 0.5), rng.uniform(0.2, 0.5)   # a rectangle, half-sizes 0.2-0.5
        return math.hypot(hx, hy), ("rect", (hx, hy))
    gap = 2 * (r + SEARCH_MARGIN) + 0.4       # surfaces (bounding discs) at least 1.0 m apart
    placed = poisson_place(rng, n, lo + 0.3, hi - 0.3, draw, gap, [(start, 1.8), (goal, 1.8)])
    obs = []
    for c, rad, (kind, size) in placed:
        if kind == "circle": obs.append(circle(c, size))
        else: obs.append(rect(c - np.array(size), c + np.array(size)))
    return dict(
        map={"name": "forest", "dimension": 2, "bounds": {"min": [0, 0], "max": [21, 21]}, "obstacles": obs,
             "description": "70 seeded-random small circles and rectangles (size 0.2-0.5 m), surfaces at least 1.0 m apart; start and goal at opposite corners."},
        robot_radius=r, start=start, goal=goal, time_limit_s=10.0,
        summary="21 x 21 m, 70 obstacles: circles of radius 0.2-0.5 m and axis-aligned rectangles of half-size "
                "0.2-0.5 m, placed by seeded rejection sampling (RandomState(20240617)) with at least 1.0 m "
                "between obstacle surfaces and 1.8 m of free space around the start and the goal, which sit in "
                "opposite corners.",
        hard="Nothing blocks the way, but nothing is straight either: about 27 m of travel through a field of "
             "1-2.5 m gaps, where long extensions and coarse steering collide and a car-like robot must keep "
             "weaving. It measures per-iteration cost and smoothness more than escape ability.")


def m_nonconvex():
    obs = []
    # a U opening west, towards the start: the straight line runs into its cup
    obs.append(polygon(place([[0, 0], [4.0, 0], [4.0, 9.0], [0, 9.0], [0, 8.1], [3.1, 8.1], [3.1, 0.9], [0, 0.9]],
                             0.0, (8.0, 5.5))))
    # an L, tilted, north-west
    obs.append(polygon(place([[0, 0], [1.0, 0], [1.0, 3.2], [3.4, 3.2], [3.4, 4.2], [0, 4.2]], -0.35, (3.0, 12.6))))
    # a five-pointed star, north-east
    obs.append(polygon(place(star(5, 2.0, 0.85), 0.2, (15.0, 15.2))))
    # a chevron (V) pointing at the goal, south-east
    obs.append(polygon(place([[0, 0], [3.0, 2.2], [0, 4.4], [0.2, 3.3], [1.6, 2.2], [0.2, 1.1]], 0.0, (13.9, 4.2))))
    # a zig-zag (lightning bolt) between the U and the goal
    obs.append(polygon(place([[0, 0], [1.1, 0], [0.6, 1.8], [1.5, 1.8], [0.7, 4.4], [-0.4, 4.4], [0.1, 2.6], [-0.8, 2.6]],
                             0.15, (15.8, 8.0))))
    # a second, smaller L (rotated), south-west
    obs.append(polygon(place([[0, 0], [3.0, 0], [3.0, 0.9], [0.9, 0.9], [0.9, 2.8], [0, 2.8]], 0.5, (3.4, 3.0))))
    # a small 4-pointed star in the middle-south
    obs.append(polygon(place(star(4, 1.2, 0.45), 0.3, (10.2, 2.6))))
    return dict(
        map={"name": "nonconvex", "dimension": 2, "bounds": {"min": [0, 0], "max": [20, 20]}, "obstacles": obs,
             "description": "Seven non-convex polygons (U, two Ls, two stars, chevron, zig-zag) between start (west) and goal (east)."},
        robot_radius=0.3, start=[2.0, 10.0, 0.0], goal=[18.5, 10.0], time_limit_s=10.0,
        summary="20 x 20 m, seven non-convex polygons: a U whose 7.2 m wide, 3.1 m deep cup opens west, towards the "
                "start, right on the start-goal line; two L shapes; a five- and a four-pointed star; a chevron; and a zig-zag "
                "bolt in front of the goal.",
        hard="The U is a local minimum on the direct line (the robot starts looking into it), and the stars' and "
             "chevron's concave notches catch extensions; once round the U, the zig-zag bolt forces one more "
             "swerve before the goal. Polygons need exact edge distances, not bounding boxes.")


def m_office():
    T = 0.15                                  # inner wall thickness
    D = 1.1                                   # door width
    W = 40.0
    obs = []
    # outer walls (on the bounds, so the render shows a building)
    obs += [rect([0, 0], [W, 0.2]), rect([0, W - 0.2], [W, W]), rect([0, 0], [0.2, W]), rect([W - 0.2, 0], [W, W])]
    # the '#' of walls between the perimeter rooms and the ring corridor (6 m deep rooms);
    # the corridor runs between the lines at 6 and 8.5 (clear width 2.35 m)
    splits = {
        "bottom": [6, 11, 15.5, 20, 24.5, 29, 34],     # x splits of the rooms along y in [0, 6]
        "top":    [6, 10.5, 16, 21, 26, 34],           # along y in [34, 40]
        "left":   [6, 11, 16.5, 22, 28, 34],           # y splits of the rooms along x in [0, 6]
        "right":  [6, 11.5, 17, 23, 28.5, 34],         # along x in [34, 40]
    }

    def corridor_doors(sp):
        out = []
        for k in range(len(sp) - 1):
            a, b = sp[k], sp[k + 1]
            out.append((a + 1.3, D) if k % 2 == 0 else (b - 1.3, D))
        return out
    # y = 6 line: corner rooms SW/SE reach their neighbours through it
    obs += wall_segments("y", 6, 0.2, W - 0.2, [(38.5, D)] + corridor_doors(splits["bottom"]), T)    # SE corner -> right room
    obs += wall_segments("y", 34, 0.2, W - 0.2, [(1.5, D)] + corridor_doors(splits["top"]), T)        # NW corner -> left room
    obs += wall_segments("x", 6, 0.2, W - 0.2, [(3.0, D)] + corridor_doors(splits["left"]), T)        # SW corner -> bottom room
    obs += wall_segments("x", 34, 0.2, W - 0.2, [(37.0, D)] + corridor_doors(splits["right"]), T)     # NE corner -> top room
    # partitions between perimeter rooms (a few with connecting doors: suites)
    suite = {("bottom", 15.5): 3.0, ("bottom", 29): 2.5, ("top", 21): 37.0, ("left", 16.5): 3.0, ("right", 23): 37.0}
    for s in splits["bottom"][1:-1]:
        obs += wall_segments("x", s, 0.2, 6, [(suite[("bottom", s)], D)] if ("bottom", s) in suite else [], T)
    for s in splits["top"][1:-1]:
        obs += wall_segments("x", s, 34, W - 0.2, [(suite[("top", s)], D)] if ("top", s) in suite else [], T)
    for s in splits["left"][1:-1]:
        obs += wall_segments("y", s, 0.2, 6, [(suite[("left", s)], D)] if ("left", s) in suite else [], T)
    for s in splits["right"][1:-1]:
        obs += wall_segments("y", s, 34, W - 0.2, [(suite[("right", s)], D)] if ("right", s) in suite else [], T)
    # the central block [8.5, 31.5]^2: an inner corridor at y in [18.75, 21.25] open at both ends,
    # four rooms below it, a big lab and two offices above it
    c0, c1 = 8.5, 31.5
    mouth = (20.0, 2.5 - T)
    obs += wall_segments("x", c0, c0 - T / 2, c1 + T / 2, [mouth, (13.6, D)], T)
    obs += wall_segments("x", c1, c0 - T / 2, c1 + T / 2, [mouth, (29.0, D)], T)
    obs += wall_segments("y", c0, c0, c1, [(23.0, D)], T)
    obs += wall_segments("y", c1, c0, c1, [(16.0, D)], T)
    obs += wall_segments("y", 18.75, c0, c1, [(12.5, D), (17.0, D), (23.0, D), (28.5, D)], T)
    obs += wall_segments("y", 21.25, c0, c1, [(11.0, D), (21.0, D), (28.0, D)], T)
    for s in (14, 20, 26):
        obs += wall_segments("x", s, c0, 18.75, [], T)
    obs += wall_segments("x", 24, 21.25, c1, [], T)
    obs += wall_segments("y", 26.4, 24, c1, [], T)
    # furniture: desks in the lab, a meeting table, desks against outer walls
    for cx in (12.0, 15.8, 19.6):
        for cy in (24.2, 28.2):
            obs.append(rect([cx - 0.8, cy - 0.4], [cx + 0.8, cy + 0.4]))
    obs.append(rect([9.5, 30.7], [14.0, 31.4]))                  # lab bench along the north wall
    obs.append(rect([26.0, 12.3], [29.5, 14.9]))                  # meeting table, lower-right central room
    obs.append(rect([2.0, 39.0], [4.0, 39.7]))                    # desk, NW corner room (start)
    obs.append(rect([36.5, 0.3], [38.5, 1.0]))                    # desk, SE corner room (goal)
    obs.append(rect([0.3, 24.0], [1.0, 26.0]))                    # desks in perimeter rooms
    obs.append(rect([17.0, 39.0], [19.5, 39.7]))
    obs.append(rect([39.0, 19.0], [39.7, 21.5]))
    obs.append(rect([21.0, 0.3], [23.5, 1.0]))
    obs.append(rect([0.3, 7.5], [1.0, 9.5]))
    return dict(
        map={"name": "office", "dimension": 2, "bounds": {"min": [0, 0], "max": [W, W]}, "obstacles": obs,
             "description": "A 40 x 40 m office floor: perimeter rooms, a ring corridor, a central block with an inner corridor, a lab and offices; 1.1 m doors, 0.15 m walls."},
        robot_radius=0.25, start=[3.0, 37.0, -math.pi / 2], goal=[37.0, 3.0], time_limit_s=30.0,
        summary="40 x 40 m, built like a lab floor: 6 m deep rooms along all four outer walls, a 2.35 m ring "
                "corridor, and a 23 x 23 m central block crossed by an inner corridor, with four rooms below it "
                "and a 15 x 10 m lab (desks) and two offices above it. Walls are 0.15 m rects (0.2 m outside), "
                "every door is 1.1 m. The start is in the north-west corner room, whose only door leads into "
                "the next room; the goal is in the south-east corner room, also reachable only through a neighbour.",
        hard="A long (about 65 m), winding route through four 1.1 m doors (0.6 m of play for the centre), "
             "past dozens of doors into dead-end rooms and suites; the ring and the inner corridor give "
             "several homotopy classes of similar length, and a car-like robot must turn 90 degrees from a "
             "2.35 m corridor into a 1.1 m door.")


def arch_mesh(x0, y0, name):
    """A Pi-shaped arch (legs 0.4 m, opening 1.4 m wide x 2.2 m high, beam 0.4 m, depth 0.6 m),
    its opening facing +-y, standing on the floor at (x0, y0) (lower-left corner)."""
    prof = [(0, 0), (0.4, 0), (0.4, 2.2), (1.8, 2.2), (1.8, 0), (2.2, 0), (2.2, 2.6), (0, 2.6)]
    tris = [(0, 1, 2), (0, 2, 7), (2, 3, 7), (3, 6, 7), (3, 4, 5), (3, 5, 6)]
    area = sum(0.5 * abs((prof[b][0] - prof[a][0]) * (prof[c][1] - prof[a][1]) - (prof[c][0] - prof[a][0]) * (prof[b][1] - prof[a][1]))
               for a, b, c in tris)
    assert abs(area - (2.2 * 2.6 - 1.4 * 2.2)) < 1e-9, area
    return prism_mesh(prof, tris, 0.0, 0.6, lambda u, v, w: (x0 + u, y0 + w, v))


def pillar_mesh(cx, cy, rad, z0, z1, sides=8, twist=0.0):
    prof = [(rad * math.cos(twist + 2 * math.pi * k / sides), rad * math.sin(twist + 2 * math.pi * k / sides)) for k in range(sides)]
    tris = [(0, k, k + 1) for k in range(1, sides - 1)]
    return prism_mesh(prof, tris, z0, z1, lambda u, v, w: (cx + u, cy + v, w))


def m_quad_1():
    rng = np.random.RandomState(20240619)
    start, goal = [1.0, 1.0, 1.0, 0.0], [9.0, 9.0, 2.5]
    ax, ay = 3.9, 5.2                                      # arch at x in [3.9, 6.1], y in [5.2, 5.8]
    V, F = arch_mesh(ax, ay, "arch")
    keep = [(start, 1.6), (goal, 1.6), ([ax + 1.1, ay + 0.3], 1.9)]
    placed = poisson_place(rng, 11, np.array([0.3, 0.3]), np.array([9.7, 9.7]), lambda: (rng.uniform(0.35, 0.7), None), 1.0, keep)
    obs = []
    for c, rad, _ in placed:
        hx = rad * rng.uniform(0.55, 0.8); hy = math.sqrt(rad * rad - hx * hx)
        if rng.uniform() < 0.55:                           # standing on the floor
            z0, z1 = 0.0, rng.uniform(1.2, 4.0)
        else:                                              # floating
            z0 = rng.uniform(0.8, 2.2); z1 = min(4.0, z0 + rng.uniform(0.6, 1.4))
        obs.append(box([c[0] - hx, c[1] - hy, z0], [c[0] + hx, c[1] + hy, z1]))
    n_floor = sum(o["min"][2] == 0 for o in obs)
    obs.append({"type": "mesh", "path": "meshes/arch.stl"})
    return dict(
        map={"name": "quad-1", "dimension": 3, "bounds": {"min": [0, 0, 0], "max": [10, 10, 4]}, "obstacles": obs,
             "description": "11 seeded-random boxes (some on the floor, some floating) and a Pi-shaped arch mesh in a 10 x 10 x 4 m volume."},
        meshes={"meshes/arch.stl": stl_text(V, F, "arch")}, mesh_checks=[("arch", V, F)],
        robot_radius=0.2, start=start, goal=goal, time_limit_s=5.0,
        summary=f"10 x 10 x 4 m, 12 obstacles: 11 boxes from seeded rejection sampling (RandomState(20240619)), "
                f"{n_floor} standing on the floor, 1.2-4 m high, {11 - n_floor} floating between 0.8 and 4 m, and an arch (a closed "
                "triangle mesh, meshes/arch.stl: 2.2 m wide, 2.6 m high, 1.4 x 2.2 m opening) near the middle. "
                "Start at 1 m height in one corner, goal at 2.5 m in the opposite corner.",
        hard="The easiest 3-D map: open space with scattered boxes to fly round, over or under, and one "
             "non-convex mesh that exercises the mesh collision path.")


def m_quad_2():
    wx0, wx1 = 4.8, 5.2                                    # wall slab
    y0, y1, z0, z1 = 6.2, 7.4, 2.2, 3.2                    # window 1.2 m wide, 1.0 m high
    obs = [box([wx0, 0, 0], [wx1, y0, 4]), box([wx0, y1, 0], [wx1, 10, 4]),
           box([wx0, y0, 0], [wx1, y1, z0]), box([wx0, y0, z1], [wx1, y1, 4]),
           box([2.2, 4.0, 0], [3.2, 8.0, 1.8]),            # a crate on the start side, below the window line
           box([6.8, 1.5, 0], [7.6, 4.5, 2.5])]            # a crate on the goal side
    return dict(
        map={"name": "quad-2", "dimension": 3, "bounds": {"min": [0, 0, 0], "max": [10, 10, 4]}, "obstacles": obs,
             "description": "A wall across the volume with one 1.2 x 1.0 m window at 2.2-3.2 m height, off the start-goal line; two crates."},
        robot_radius=0.2, start=[1.5, 3.0, 1.0, 0.0], goal=[8.5, 3.0, 1.0], time_limit_s=5.0,
        summary="10 x 10 x 4 m. A 0.4 m wall at x = 5 closes the whole cross-section except one window, "
                "1.2 m wide and 1.0 m high (3 x 2.5 robot diameters), at y = 6.2-7.4 m and z = 2.2-3.2 m; a crate "
                "on each side. Start and goal are at 1 m height, 3.2 m to the side of the window's line.",
        hard="The only way through is a small window that lies 3-4 m sideways and 1.7 m up from the straight "
             "line: the robot has to climb (vertical speed 0.5 m/s) and slide sideways before the wall, then "
             "descend on the other side. A sampling planner must find a 1.2 x 1.0 x 0.4 m hole in a 40 m2 wall.")


def m_quad_3():
    rng = np.random.RandomState(20240620)
    L, H = 12.0, 4.0
    start, goal = [0.8, 0.8, 1.2, 0.0], [11.2, 11.2, 2.0]
    placed = poisson_place(rng, 48, np.array([0.2, 0.2]), np.array([L - 0.2, L - 0.2]), lambda: (rng.uniform(0.25, 0.45), None),
                           0.8, [(start, 1.4), (goal, 1.4)])
    obs, meshes, checks = [], {}, []
    nmesh = 0
    for i, (c, rad, _) in enumerate(placed):
        kind = rng.uniform()
        if nmesh < 2 and i in (7, 29):                     # two octagonal pillars as OBJ meshes
            nmesh += 1
            V, F = pillar_mesh(c[0], c[1], rad, 0.0, H, 8, twist=rng.uniform(0, math.pi / 4))
            p = f"meshes/quad-3-pillar-{nmesh}.obj"
            meshes[p] = obj_text(V, F, f"quad-3-pillar-{nmesh}"); checks.append((p, V, F))
            obs.append({"type": "mesh", "path": p})
        elif kind < 0.45:                                  # square box pillar, floor to ceiling
            h = rad / math.sqrt(2)
            obs.append(box([c[0] - h, c[1] - h, 0], [c[0] + h, c[1] + h, H]))
        elif kind < 0.8:                                   # a stack of touching spheres, floor to ceiling
            n = int(math.ceil(H / (2 * rad)))
            rr = H / (2 * n)
            rr = min(rr, rad)
            n = int(math.ceil(H / (2 * rr)))
            for k in range(n):
                obs.append(sphere([c[0], c[1], rr + 2 * rr * k], rr))
        else:                                              # a short stack (2-3 spheres) to fly over
            k_n = 2 + int(rng.uniform() < 0.5)
            for k in range(k_n):
                obs.append(sphere([c[0], c[1], rad + 2 * rad * k], rad))
    return dict(
        map={"name": "quad-3", "dimension": 3, "bounds": {"min": [0, 0, 0], "max": [L, L, H]}, "obstacles": obs,
             "description": "A forest of 48 pillars in 12 x 12 x 4 m: square box pillars, stacks of touching spheres (floor to ceiling or short), and two octagonal OBJ mesh pillars."},
        meshes=meshes, mesh_checks=checks,
        robot_radius=0.2, start=start, goal=goal, time_limit_s=5.0,
        summary="12 x 12 x 4 m, 48 pillars from seeded rejection sampling (RandomState(20240620)), footprints "
                "0.25-0.45 m in radius and at least 0.8 m apart: floor-to-ceiling square box pillars, "
                "floor-to-ceiling stacks of touching spheres, short stacks of 2-3 spheres that can be flown over, "
                "and two octagonal pillars stored as OBJ meshes (meshes/quad-3-pillar-*.obj). Start and goal in "
                "opposite corners.",
        hard="A dense 3-D clutter of about 15 m diagonal travel: gaps of 0.8-2 m between pillars, stacked spheres "
             "with waists the robot must not cut into, and short stacks that make flying over a shortcut.")


def m_quad_4():
    L, H = 10.0, 6.0
    s0, s1 = 2.9, 3.1                                      # the slab between the floors
    hx0, hx1, hy0, hy1 = 8.0, 9.0, 8.0, 9.0                # a 1.0 x 1.0 m hole (2.5 robot diameters)
    obs = [box([0, 0, s0], [hx0, L, s1]), box([hx1, 0, s0], [L, L, s1]),
           box([hx0, 0, s0], [hx1, hy0, s1]), box([hx0, hy1, s0], [hx1, L, s1]),
           box([0, 4.4, 0], [7.0, 4.7, s0]),               # ground floor: a wall the robot must go round (east)
           box([5.0, 3.0, s1], [5.3, L, H]),               # upper floor: a wall to go round (south)
           box([1.0, 7.0, 0], [2.5, 8.5, 1.2]),            # furniture
           box([7.0, 1.0, s1], [8.5, 2.0, 4.0])]
    return dict(
        map={"name": "quad-4", "dimension": 3, "bounds": {"min": [0, 0, 0], "max": [L, L, H]}, "obstacles": obs,
             "description": "Two floors (0-2.9 m, 3.1-6 m) joined only through a 1.0 x 1.0 m hole in the 0.2 m slab, far from start and goal; a wall on each floor."},
        robot_radius=0.2, start=[1.5, 1.5, 1.0, 0.0], goal=[1.5, 1.5, 4.5], time_limit_s=5.0,
        summary="10 x 10 x 6 m, two storeys: a 0.2 m slab at z = 2.9-3.1 m covers the whole floor except a "
                "1.0 x 1.0 m hole (2.5 robot diameters) at x, y = 8-9 m. The goal is 3.5 m straight above the start. "
                "A wall on the ground floor (y = 4.4-4.7 m, x < 7 m) and one upstairs (x = 5-5.3 m, y > 3 m) "
                "force detours, plus two pieces of furniture.",
        hard="The goal is right above the start, so the straight line and every greedy extension hit the slab; "
             "the only connection is a small hole 10 m away diagonally, which the robot must find and climb "
             "through vertically (0.5 m/s), after going round a wall on each floor. The hardest of the "
             "quadrotor maps.")


def m_lab():
    obs = [box([1.8, 1.6, 0.0], [2.6, 3.9, 1.8]),          # a 1.8 m high cabinet on the start-goal line
           box([3.7, 0.0, 0.0], [4.5, 2.3, 2.5]),          # a floor-to-ceiling shelf against the south wall
           box([3.7, 3.3, 0.0], [4.5, 5.5, 1.4])]          # a 1.4 m crate against the north wall
    return dict(
        map={"name": "lab", "dimension": 3, "bounds": {"min": [0, 0, 0], "max": [6.5, 5.5, 2.5]}, "obstacles": obs,
             "description": "A 6.5 x 5.5 x 2.5 m room with three boxes: a cabinet on the start-goal line, a floor-to-ceiling shelf and a crate leaving a 1 m slot."},
        robot_radius=0.2, start=[0.5, 2.75, 1.0, 0.0], goal=[6.0, 2.75, 1.0], time_limit_s=5.0,
        summary="6.5 x 5.5 x 2.5 m (the paper's lab size), three boxes: a 0.8 x 2.3 x 1.8 m cabinet right on the "
                "start-goal line, and behind it a floor-to-ceiling shelf and a 1.4 m high crate against opposite "
                "walls that leave a 1.0 m slot between them. Start 0.5 m from the west wall at 1 m height, goal "
                "0.5 m from the east wall.",
        hard="Small and quick, but every way is tight: over the cabinet (0.7 m under the ceiling), round it and "
             "then through the 1 m slot, or over the crate (1.1 m under the ceiling).")


BUILDERS = [m_bugtrap, m_narrow_passage_1, m_narrow_passage_2, m_forest, m_nonconvex, m_office,
            m_quad_1, m_quad_2, m_quad_3, m_quad_4, m_lab]


def models_for(dim): return ["unicycle", "bicycle"] if dim == 2 else ["quadrotor"]


# The OMPL baselines' budgets on our maps, 5 to 30 s by difficulty as the paper gave its own
# (problems.json of the paper maps carries them likewise).
BASELINE_TIME_LIMIT_S = {"bugtrap": 10, "narrow-passage-1": 10, "narrow-passage-2": 30, "forest": 10,
                         "nonconvex": 10, "office": 30, "quad-1": 5, "quad-2": 10, "quad-3": 10,
                         "quad-4": 30, "lab": 10}


def make_problem(name, spec):
    p = {"name": name, "map": f"{name}.map.json", "model": models_for(spec["map"]["dimension"])[0],
         "robot_radius": spec["robot_radius"], "start": R(spec["start"], 6), "goal": R(spec["goal"], 6),
         "goal_radius": 0.3, "time_limit_s": spec["time_limit_s"],
         "baseline_time_limit_s": BASELINE_TIME_LIMIT_S[name], "params": {}}
    if spec.get("limits"): p["limits"] = spec["limits"]
    return p


# ---------------------------------------------------------------------------------------
# writing
# ---------------------------------------------------------------------------------------

def dump_map(m):
    head = {k: v for k, v in m.items() if k != "obstacles"}
    lines = ["{"] + [f"  {json.dumps(k)}: {json.dumps(v)}," for k, v in head.items()]
    lines.append('  "obstacles": [')
    lines.append(",\n".join("    " + json.dumps(o) for o in m["obstacles"]))
    lines.append("  ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


def dump_problem(p):
    return "{\n" + ",\n".join(f"  {json.dumps(k)}: {json.dumps(v)}" for k, v in p.items()) + "\n}\n"


def dump_set(problems):
    lines = ['{', '  "problems": [']
    lines.append(",\n".join("    " + json.dumps(p) for p in problems))
    lines += ["  ]", "}"]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------
# checks
# ---------------------------------------------------------------------------------------

def segments_intersect(p1, p2, q1, q2):
    def orient(a, b, c): return np.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    return orient(p1, p2, q1) * orient(p1, p2, q2) < 0 and orient(q1, q2, p1) * orient(q1, q2, p2) < 0


def check_polygon(pts, where):
    pts = np.asarray(pts, float); n = len(pts)
    if n < 3: raise SystemExit(f"{where}: polygon with fewer than 3 points")
    area = 0.5 * sum(pts[i, 0] * pts[(i + 1) % n, 1] - pts[(i + 1) % n, 0] * pts[i, 1] for i in range(n))
    if abs(area) < 1e-6: raise SystemExit(f"{where}: degenerate polygon")
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1: continue
            if segments_intersect(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]):
                raise SystemExit(f"{where}: polygon edges {i} and {j} cross")


def load_verify():
    if not SHARED_VERIFY.exists(): return None
    sys.dont_write_bytecode = True                  # leave no __pycache__ in shared/tools
    spec = importlib.util.spec_from_file_location("bowc_verify_traj", SHARED_VERIFY)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def grid_for(world, res):
    dim = world.dim
    n = [int(round((world.hi[k] - world.lo[k]) / res)) for k in range(dim)]
    axes = [world.lo[k] + (np.arange(n[k]) + 0.5) * res for k in range(dim)]
    G = np.meshgrid(*axes, indexing="ij")
    P = np.stack([g.ravel() for g in G], axis=1)
    return n, axes, P


def grid_clearance(world, res, cap=1.5):
    n, axes, P = grid_for(world, res)
    C = np.empty(len(P))
    step = 200000
    for i in range(0, len(P), step):
        C[i:i + step] = world.clearance(P[i:i + step], cap=cap)
    return C.reshape(n), axes


def neighbour_offsets(dim):
    offs = []
    for o in np.ndindex(*([3] * dim)):
        o = tuple(x - 1 for x in o)
        if any(o): offs.append(o)
    return offs


class Grid:
    """A padded, flattened node grid with clearances, for the searches."""

    def __init__(self, C, axes, res, r):
        self.dim = C.ndim; self.res = res; self.r = r; self.axes = axes
        self.shape = tuple(s + 2 for s in C.shape)
        Cp = np.full(self.shape, -1.0); Cp[tuple(slice(1, -1) for _ in range(self.dim))] = C
        self.C = Cp
        self.flat = Cp.ravel().tolist()
        st = [1] * self.dim
        for k in range(self.dim - 2, -1, -1): st[k] = st[k + 1] * self.shape[k + 1]
        self.strides = st
        self.need = r + SEARCH_MARGIN
        self.nbrs = []
        for o in neighbour_offsets(self.dim):
            L = res * math.sqrt(sum(x * x for x in o))
            self.nbrs.append((sum(o[k] * st[k] for k in range(self.dim)), L, 2 * r + L))

    def index(self, ijk): return sum((ijk[k] + 1) * self.strides[k] for k in range(self.dim))

    def coords(self, idx):
        out = []
        for k in range(self.dim):
            q, idx = divmod(idx, self.strides[k])
            out.append(self.axes[k][q - 1])
        return np.array(out)

    def free(self, idx): return self.flat[idx] >= self.need

    def snap(self, p, cp):
        """The nearest free node joined to point p (clearance cp) by a provably clear segment."""
        best = None
        base = [int(math.floor((p[k] - self.axes[k][0]) / self.res)) for k in range(self.dim)]
        for o in np.ndindex(*([6] * self.dim)):
            ijk = [base[k] + o[k] - 2 for k in range(self.dim)]
            if any(not (0 <= ijk[k] < len(self.axes[k])) for k in range(self.dim)): continue
            idx = self.index(ijk)
            if not self.free(idx): continue
            d = float(np.linalg.norm(self.coords(idx) - p))
            if self.flat[idx] + cp - d >= 2 * self.r and (best is None or d < best[1]): best = (idx, d)
        return best


def dijkstra(grid, src, dst=None, heuristic=None):
    """Shortest paths over free nodes, edges only where provably clear. With dst and a
    heuristic (node -> lower bound to dst) it is A* and stops at dst."""
    flat, nbrs, need = grid.flat, grid.nbrs, grid.need
    dist = {src: 0.0}; parent = {src: -1}
    h0 = heuristic(src) if heuristic else 0.0
    heap = [(h0, 0.0, src)]
    done = set()
    while heap:
        f, g, u = heapq.heappop(heap)
        if u in done: continue
        done.add(u)
        if u == dst: break
        cu = flat[u]
        for d, L, thr in nbrs:
            v = u + d
            cv = flat[v]
            if cv < need or cu + cv < thr or v in done: continue
            ng = g + L
            if ng < dist.get(v, 1e18):
                dist[v] = ng; parent[v] = u
                heapq.heappush(heap, (ng + (heuristic(v) if heuristic else 0.0), ng, v))
    return dist, parent


def path_from(parent, node):
    out = []
    while node != -1:
        out.append(node); node = parent[node]
    return out


def bicycle_search(grid, hdist, start, goal, goal_radius, r, wheelbase, delta_max, max_expansions=400000):
    """Forward-only hybrid A* with the bicycle's minimum turning radius: arcs of 0.3 m with
    curvature in {0, +-k/2, +-k}; every arc point (5 cm apart) must lie on a node with
    clearance >= r + SEARCH_MARGIN, which leaves >= r + 0.015 m of exact clearance."""
    kmax = math.tan(delta_max) / wheelbase
    ds, nsub = 0.3, 6
    prims = []
    for k in (-kmax, -kmax / 2, 0.0, kmax / 2, kmax):
        pts = []
        for j in range(1, nsub + 1):
            s = ds * j / nsub
            if abs(k) < 1e-12: pts.append((s, 0.0, 0.0))
            else: pts.append((math.sin(k * s) / k, (1 - math.cos(k * s)) / k, k * s))
        prims.append(pts)
    res = grid.res; x0, y0 = grid.axes[0][0], grid.axes[1][0]
    nx, ny = len(grid.axes[0]), len(grid.axes[1])
    st = grid.strides; flat = grid.flat; need = grid.need
    NH = 72; cell = 0.15

    def node_of(x, y):
        i = int(round((x - x0) / res)); j = int(round((y - y0) / res))
        if not (0 <= i < nx and 0 <= j < ny): return None
        return (i + 1) * st[0] + (j + 1) * st[1]

    def h(x, y):
        n = node_of(x, y)
        return hdist.get(n, 1e18) if n is not None else 1e18

    def key(x, y, th): return (int(math.floor(x / cell)), int(math.floor(y / cell)), int(round(th / (2 * math.pi / NH))) % NH)

    sx, sy, sth = start
    heap = [(1.5 * h(sx, sy), 0.0, sx, sy, sth)]
    seen = {key(sx, sy, sth)}
    exp = 0
    gx, gy = goal
    while heap:
        f, g, x, y, th = heapq.heappop(heap)
        exp += 1
        if exp > max_expansions: return None, exp
        c, s = math.cos(th), math.sin(th)
        for pts in prims:
            ok = True; reached = False
            for px, py, pth in pts:
                wx, wy = x + c * px - s * py, y + s * px + c * py
                n = node_of(wx, wy)
                if n is None or flat[n] < need: ok = False; break
                if (wx - gx) ** 2 + (wy - gy) ** 2 <= goal_radius ** 2: reached = True; break
            if not ok: continue
            if reached: return g + ds, exp
            nx_, ny_, nth = wx, wy, th + pts[-1][2]
            kk = key(nx_, ny_, nth)
            if kk in seen: continue
            hh = h(nx_, ny_)
            if hh >= 1e17: continue
            seen.add(kk)
            heapq.heappush(heap, (g + ds + 1.5 * hh, g + ds, nx_, ny_, nth))
    return None, exp


def check_problem(problem, mapd, base, verify_mod, bicycle=True, log=print, want_path=False):
    """All checks of one problem; returns a dict of numbers (and the path if want_path)."""
    name = problem["name"]
    dim = int(mapd.get("dimension", 2))
    r = float(problem["robot_radius"])
    for i, o in enumerate(mapd["obstacles"]):
        if o["type"] == "polygon": check_polygon(o["points"], f"{name}: obstacle {i}")
    world = World(mapd, base)
    for o in world.obs:
        if o["type"] == "mesh":
            T = o["tris"]
            if len(T) < 4: raise SystemExit(f"{name}: mesh {o['path']} has fewer than 4 triangles")
    start = np.array(problem["start"][:dim], float); goal = np.array(problem["goal"][:dim], float)
    if len(problem["start"]) != dim + 1 or len(problem["goal"]) != dim:
        raise SystemExit(f"{name}: start must be [{'x, y, theta' if dim == 2 else 'x, y, z, yaw'}] and goal a {dim}-D position")
    cs, cg = (float(world.clearance(p)[0]) for p in (start, goal))
    for what, c in (("start", cs), ("goal", cg)):
        if c < r + START_GOAL_MARGIN:
            raise SystemExit(f"{name}: {what} clearance {c:.4f} m < robot_radius + {START_GOAL_MARGIN} = {r + START_GOAL_MARGIN:.4f} m")
    # cross-check the geometry with the project's checker
    xcheck = "skipped (no ../shared/tools/verify_traj.py)"
    if verify_mod is not None:
        vw = verify_mod.VectorWorld(mapd, pathlib.Path(base))
        rng = np.random.RandomState(1)
        pts = [start, goal] + list(world.lo + rng.uniform(size=(150, dim)) * (world.hi - world.lo))
        for o in world.obs:                                        # and points around (and in) each obstacle
            if o["type"] in ("rect", "box"): lo, hi = np.array(o["min"]), np.array(o["max"])
            elif o["type"] in ("circle", "sphere"): lo, hi = np.array(o["center"]) - o["radius"], np.array(o["center"]) + o["radius"]
            elif o["type"] == "polygon": lo, hi = np.min(o["points"], axis=0), np.max(o["points"], axis=0)
            else: lo, hi = o["bbox"]
            pts += list(lo - 0.3 + rng.uniform(size=(4, dim)) * (hi - lo + 0.6))
        mine = world.clearance(np.array(pts))
        worst = max(abs(vw.clearance(p) - m) for p, m in zip(pts, mine))
        if worst > 1e-7: raise SystemExit(f"{name}: signed distances disagree with verify_traj.VectorWorld by {worst:.3g} m")
        xcheck = f"agrees with VectorWorld on {len(pts)} points (max diff {worst:.1e})"
    # grid search
    res = GRID_RES[dim]
    C, axes = grid_clearance(world, res)
    grid = Grid(C, axes, res, r)
    s_node, g_node = grid.snap(start, cs), grid.snap(goal, cg)
    if s_node is None or g_node is None:
        raise SystemExit(f"{name}: no free grid node next to the {'start' if s_node is None else 'goal'}")
    if dim == 2:
        dist, parent = dijkstra(grid, g_node[0])                     # the whole field, reused below
    else:
        gx, gy, gz = grid.coords(g_node[0]).tolist()
        st0, st1 = grid.strides[0], grid.strides[1]
        ax0, ax1, ax2 = (np.concatenate([[0.0], a, [0.0]]).tolist() for a in grid.axes)

        def heur(v):
            i, rem = divmod(v, st0); j, k = divmod(rem, st1)
            return math.sqrt((ax0[i] - gx) ** 2 + (ax1[j] - gy) ** 2 + (ax2[k] - gz) ** 2)
        dist, parent = dijkstra(grid, s_node[0], g_node[0], heuristic=heur)
    key = s_node[0] if dim == 2 else g_node[0]
    if key not in dist:
        raise SystemExit(f"{name}: NOT SOLVABLE: no collision-free grid path (clearance >= r + {SEARCH_MARGIN}) from start to goal")
    length = dist[key] + s_node[1] + g_node[1]
    out = {"name": name, "dim": dim, "start_clearance": cs, "goal_clearance": cg, "grid_path_m": length,
           "grid_res": res, "free_fraction": float((C >= r + SEARCH_MARGIN).mean()), "xcheck": xcheck,
           "straight_m": float(np.linalg.norm(goal - start))}
    if want_path:
        nodes = path_from(parent, key)
        if dim == 3: nodes = nodes[::-1]
        out["path"] = [start.tolist()] + [grid.coords(n).tolist() for n in nodes] + [goal.tolist()]
    if dim == 2 and bicycle:
        lim = dict(BICYCLE_DEFAULTS, **{k: v for k, v in (problem.get("limits") or {}).get("bicycle", {}).items() if k in BICYCLE_DEFAULTS})
        blen, exp = bicycle_search(grid, dist, problem["start"], goal, float(problem["goal_radius"]), r, lim["wheelbase"], lim["delta_max"])
        if blen is None:
            raise SystemExit(f"{name}: the bicycle (wheelbase {lim['wheelbase']}, forward only) finds no path "
                             f"(hybrid A*, {exp} expansions): widen the passages or set limits.bicycle")
        out["bicycle_path_m"] = blen; out["bicycle_expansions"] = exp
    log(f"  {name}: start clearance {cs:.3f}, goal clearance {cg:.3f} (need {r + START_GOAL_MARGIN:.3f}); "
        f"grid path {length:.2f} m (straight {out['straight_m']:.2f} m)"
        + (f"; bicycle path {out['bicycle_path_m']:.1f} m" if "bicycle_path_m" in out else "") + f"; geometry {xcheck}")
    return out


def check_dir(d, names=None, bicycle=True, log=print):
    d = pathlib.Path(d)
    vm = load_verify()
    pset = json.loads((d / "problems.json").read_text())["problems"]
    results = []
    for p in pset:
        if names and p["name"] not in names: continue
        single = json.loads((d / f"{p['name']}.problem.json").read_text())
        mapd = json.loads((d / single["map"]).read_text())
        dim = int(mapd.get("dimension", 2))
        if p.get("models") != models_for(dim) or "model" in p:
            raise SystemExit(f"{p['name']}: problems.json entry must list models {models_for(dim)} and no model")
        if single["model"] != models_for(dim)[0]: raise SystemExit(f"{p['name']}: default model should be {models_for(dim)[0]}")
        same = {k: v for k, v in single.items() if k != "model"}
        if same != {k: v for k, v in p.items() if k != "models"}:
            raise SystemExit(f"{p['name']}: problems.json entry differs from {p['name']}.problem.json")
        results.append(check_problem(single, mapd, d, vm, bicycle=bicycle, log=log))
    return results


# ---------------------------------------------------------------------------------------
# README
# ---------------------------------------------------------------------------------------

def readme(specs, results):
    res = {r["name"]: r for r in results}
    L = ["# BOWConnect maps", "",
         "The project's own benchmark maps: vector maps in the JSON format of `docs/FORMATS.md`, each with a",
         "default problem. Everything in this folder, this README included, is written by",
         "`generate_maps.py` (Debian `python3` + `python3-numpy`, deterministic); do not edit the JSON by hand,",
         "change the generator and run it:", "",
         "```sh", "/usr/bin/python3 maps/generate_maps.py           # regenerate and check everything",
         "/usr/bin/python3 maps/generate_maps.py --check   # check the files as they are", "```", "",
         "Files: `NAME.map.json` (the map), `NAME.problem.json` (its default problem, with the default model),",
         "`problems.json` (the set of all default problems; each lists the `models` that fit its map: 2-D maps",
         "fit `unicycle` and `bicycle`, 3-D maps fit `quadrotor`) and `meshes/` (closed triangle meshes used by",
         "3-D maps, referenced relative to the map file). Pictures are rendered by `bowconnect render` into `img/`.", "",
         "What the generator checks, for every problem, before it writes anything:", "",
         f"- start and goal lie inside the bounds with exact clearance >= robot radius + {START_GOAL_MARGIN} m (analytic",
         "  signed distances, cross-checked against `shared/tools/verify_traj.py`'s `VectorWorld` when it is there);",
         f"- a grid search over nodes with clearance >= robot radius + {SEARCH_MARGIN} m ({GRID_RES[2]} m, 8-connected in 2-D;",
         f"  {GRID_RES[3]} m, 26-connected in 3-D; each edge provably collision-free) connects start and goal; its length",
         "  is the \"grid path\" below (a slight over-estimate of the shortest path);",
         "- in 2-D, a forward-only hybrid A* with the bicycle's minimum turning radius (problem limits applied)",
         "  also finds a path, so the map fits the bicycle too;",
         "- polygons are simple; meshes are closed, consistently oriented outwards.", "",
         "| map | dim | bounds (m) | obstacles | robot radius (m) | time limit (s) | straight (m) | grid path (m) | models |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for sp in specs:
        m = sp["map"]; n = m["name"]; r = res[n]
        size = " x ".join(f"{hi - lo:g}" for lo, hi in zip(m["bounds"]["min"], m["bounds"]["max"]))
        L.append(f"| [{n}](#{n}) | {m['dimension']} | {size} | {len(m['obstacles'])} | {sp['robot_radius']} | "
                 f"{sp['time_limit_s']:g} | {r['straight_m']:.1f} | {r['grid_path_m']:.1f} | {', '.join(models_for(m['dimension']))} |")
    L.append("")
    for sp in specs:
        m = sp["map"]; n = m["name"]; r = res[n]
        kinds = {}
        for o in m["obstacles"]: kinds[o["type"]] = kinds.get(o["type"], 0) + 1
        L += [f"## {n}", "", f"![{n}](img/{n}.png)", "", sp["summary"], "",
              f"- obstacles: {len(m['obstacles'])} ({', '.join(f'{v} {k}' for k, v in kinds.items())})",
              f"- robot radius {sp['robot_radius']} m, goal radius 0.3 m, time limit {sp['time_limit_s']:g} s, default model "
              f"{models_for(m['dimension'])[0]}" + (f", limits {json.dumps(sp['limits'])}" if sp.get("limits") else ""),
              f"- start {R(sp['start'], 3)}, goal {R(sp['goal'], 3)}; clearance {r['start_clearance']:.2f} m / {r['goal_clearance']:.2f} m",
              f"- straight line {r['straight_m']:.1f} m, grid path {r['grid_path_m']:.1f} m"
              + (f", bicycle hybrid-A* path {r['bicycle_path_m']:.1f} m" if "bicycle_path_m" in r else ""),
              "", f"What makes it hard: {sp['hard']}", ""]
    return "\n".join(L)


# ---------------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(HERE), help="output folder (default: beside this script)")
    ap.add_argument("--check", action="store_true", help="check the files in --out instead of generating")
    ap.add_argument("--only", nargs="*", help="with --check: check only these maps")
    ap.add_argument("--no-bicycle", action="store_true", help="skip the bicycle hybrid-A* check")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    if a.check:
        print(f"checking {out}")
        check_dir(out, a.only, bicycle=not a.no_bicycle)
        print("all checks passed")
        return
    specs = []
    for b in BUILDERS:
        sp = b(); specs.append(sp)
    names = [sp["map"]["name"] for sp in specs]
    assert len(set(names)) == len(names)
    stage = pathlib.Path(tempfile.mkdtemp(prefix="bowc-maps-"))
    try:
        problems = []
        for sp in specs:
            n = sp["map"]["name"]
            for rel, text in sp.get("meshes", {}).items():
                (stage / rel).parent.mkdir(parents=True, exist_ok=True)
                (stage / rel).write_text(text)
            for what, V, F in sp.get("mesh_checks", []): check_mesh(V, F, what)
            (stage / f"{n}.map.json").write_text(dump_map(sp["map"]))
            p = make_problem(n, sp)
            (stage / f"{n}.problem.json").write_text(dump_problem(p))
            entry = {k: v for k, v in p.items() if k != "model"}
            entry["models"] = models_for(sp["map"]["dimension"])
            problems.append(entry)
        (stage / "problems.json").write_text(dump_set(problems))
        print(f"checking {len(specs)} problems")
        results = check_dir(stage, None, bicycle=not a.no_bicycle)
        (stage / "README.md").write_text(readme(specs, results))
        out.mkdir(parents=True, exist_ok=True)
        written = []
        for f in sorted(stage.rglob("*")):
            if f.is_dir(): continue
            rel = f.relative_to(stage)
            dst = out / rel
            dst.parent.mkdir(parents=True, exist_ok=True)
            if not dst.exists() or not filecmp.cmp(f, dst, shallow=False):
                shutil.copyfile(f, dst); written.append(str(rel))
        print(f"wrote {len(written)} changed file(s) to {out}" + (": " + ", ".join(written) if written else ""))
    finally:
        shutil.rmtree(stage, ignore_errors=True)


if __name__ == "__main__":
    main()
