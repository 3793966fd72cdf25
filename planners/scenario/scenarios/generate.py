#!/usr/bin/env python3
"""Writes Junction's built-in scenario suite (planners/scenario/scenarios/*.yaml and suite.txt).

Usage: python3 planners/scenario/scenarios/generate.py [output-dir]   (default: this script's directory)

The geometry is documented in docs/scenarios.md. In short: roads are 12 units wide with two 6-unit
lanes and right-hand traffic, so a lane centreline lies 3 units right of the road centreline. A
robot follows a chain of lane centrelines; consecutive lanes meet at a corner that is rounded by a
circular arc (radius 3 for a right turn, 9 for a left turn at a cross, given radii elsewhere),
sampled every <= 0.5 units. Queued robots stand 4 units apart (length 3.2 plus a 0.8 gap); the
first stands with its front 0.4 before the intersection box. Goals are slots 4 units apart from the
far map edge, and the first robot sent to an exit gets the farthest slot.

The output is deterministic (no randomness); rerun it after editing and commit both.
"""

import json
import math
import os
import sys

ROBOT_LENGTH = 3.2
ROBOT_WIDTH = 0.8
SLOT = 4.0          # queue spacing: robot length + 0.8 gap
LANE_OFFSET = 3.0   # lane centreline offset from the road centreline
HALF_ROAD = 6.0     # half road width: the intersection box is 12 x 12
ARC_STEP = 0.5      # maximal arc length between two reference points on an arc
RIGHT_RADIUS = 3.0  # right turn at a cross: around the near block corner
LEFT_RADIUS = 9.0   # left turn at a cross: around the far-left box corner


def unit(theta):
    return (math.cos(theta), math.sin(theta))


def add(p, q, s=1.0):
    return (p[0] + s * q[0], p[1] + s * q[1])


def cross2(a, b):
    return a[0] * b[1] - a[1] * b[0]


class Lane:
    """A directed lane centreline: the line through `point` with heading `theta`."""

    def __init__(self, point, theta):
        self.point = point
        self.theta = theta

    def at(self, t):
        return add(self.point, unit(self.theta), t)

    def param(self, p):
        u = unit(self.theta)
        return (p[0] - self.point[0]) * u[0] + (p[1] - self.point[1]) * u[1]

    def key(self):
        """The same directed line gives the same key, whatever point defines it."""
        u = unit(self.theta)
        return (round(math.cos(self.theta), 6), round(math.sin(self.theta), 6), round(cross2(u, self.point), 6))


def road_lane(centre, theta):
    """The right-hand lane, heading theta, of the road whose centreline passes through `centre`."""
    u = unit(theta)
    right = (u[1], -u[0])
    return Lane(add(centre, right, LANE_OFFSET), theta)


def meet(a, b):
    """Intersection of two non-parallel lanes."""
    ua, ub = unit(a.theta), unit(b.theta)
    d = (b.point[0] - a.point[0], b.point[1] - a.point[1])
    t = cross2(d, ub) / cross2(ua, ub)
    return a.at(t)


def fillet_polyline(corners, radii):
    """Polyline through corners[0] .. corners[-1] with each interior corner rounded by an arc."""
    out = [corners[0]]
    for i in range(1, len(corners) - 1):
        p0, p1, p2 = corners[i - 1], corners[i], corners[i + 1]
        a0 = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
        a1 = math.atan2(p2[1] - p1[1], p2[0] - p1[0])
        turn = math.remainder(a1 - a0, 2 * math.pi)
        r = radii[i - 1]
        if abs(turn) < 1e-9 or r <= 0:
            out.append(p1)
            continue
        tangent = r * math.tan(abs(turn) / 2)
        assert tangent <= math.dist(p0, p1) + 1e-9 and tangent <= math.dist(p1, p2) + 1e-9, "arc does not fit"
        t0 = add(p1, unit(a0), -tangent)
        side = 1.0 if turn > 0 else -1.0  # centre on the left for a left turn
        centre = add(t0, unit(a0 + side * math.pi / 2), r)
        start_angle = math.atan2(t0[1] - centre[1], t0[0] - centre[0])
        n = max(1, math.ceil(r * abs(turn) / ARC_STEP))
        for k in range(n + 1):
            ang = start_angle + turn * k / n
            out.append((centre[0] + r * math.cos(ang), centre[1] + r * math.sin(ang)))
    out.append(corners[-1])
    return [p for i, p in enumerate(out) if i == 0 or math.dist(p, out[i - 1]) > 1e-9]


def exit_point(lane, width, height):
    """Where the lane leaves the map rectangle, going forward."""
    u = unit(lane.theta)
    ts = []
    for axis, limit in ((0, width), (1, height)):
        if abs(u[axis]) > 1e-12:
            for bound in (0.0, limit):
                t = (bound - lane.point[axis]) / u[axis]
                q = lane.at(t)
                if t > -1e9 and -1e-6 <= q[0] <= width + 1e-6 and -1e-6 <= q[1] <= height + 1e-6:
                    ts.append(t)
    return max(ts)


class Builder:
    def __init__(self, name, description, size, obstacles):
        self.name = name
        self.description = description
        self.size = size  # number or (W, H)
        self.width, self.height = (size, size) if not isinstance(size, tuple) else size
        self.obstacles = obstacles
        self.robots = []
        self.exit_counts = {}
        self.queue_counts = {}
        self.planner = {}

    def robot(self, approach, entry, lanes, radii, reference=True):
        """A robot queued on `approach` (a key) before `entry` (the parameter on lanes[0] where it
        enters the first intersection), following `lanes` with the given corner radii."""
        k = self.queue_counts.get(approach, 0)
        self.queue_counts[approach] = k + 1
        first, last = lanes[0], lanes[-1]
        start_t = entry - ROBOT_LENGTH / 2 - 0.4 - SLOT * k
        start = first.at(start_t)
        g = self.exit_counts.get(last.key(), 0)
        self.exit_counts[last.key()] = g + 1
        goal_t = exit_point(last, self.width, self.height) - ROBOT_LENGTH / 2 - 0.4 - SLOT * g
        goal = last.at(goal_t)
        corners = [start]
        used_radii = []
        for a, b, r in zip(lanes, lanes[1:], radii):
            corners.append(meet(a, b))
            used_radii.append(r)
        corners.append(goal)
        spec = {"id": "r%d" % (len(self.robots) + 1), "start": (start[0], start[1], first.theta),
                "goal": (goal[0], goal[1], last.theta)}
        if reference:
            spec["reference"] = fillet_polyline(corners, used_radii)
        self.robots.append(spec)

    def pose_robot(self, start, goal):
        """A robot with no reference: the loader plans one."""
        self.robots.append({"id": "r%d" % (len(self.robots) + 1), "start": start, "goal": goal})

    def write(self, directory):
        lines = ["# Generated by planners/scenario/scenarios/generate.py: edit the generator, not this file.",
                 "name: " + self.name,
                 "description: " + json.dumps(self.description),
                 "map:",
                 "  size: " + (num(self.size) if not isinstance(self.size, tuple)
                               else "[%s, %s]" % (num(self.size[0]), num(self.size[1]))),
                 "  obstacles:"]
        for poly in self.obstacles:
            lines.append("    - " + points(poly))
        lines.append("robot_defaults: {length: %s, width: %s, max_speed: 1.0}" % (num(ROBOT_LENGTH), num(ROBOT_WIDTH)))
        lines.append("robots:")
        for r in self.robots:
            lines.append("  - id: " + r["id"])
            lines.append("    start: " + pose(r["start"]))
            lines.append("    goal: " + pose(r["goal"]))
            if "reference" in r:
                lines.append("    reference: " + points(r["reference"]))
        if self.planner:
            lines.append("planner: {%s}" % ", ".join("%s: %s" % kv for kv in sorted(self.planner.items())))
        with open(os.path.join(directory, self.name + ".yaml"), "w") as f:
            f.write("\n".join(lines) + "\n")


def num(v):
    s = "%.4f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def points(pts):
    return "[" + ", ".join("[%s, %s]" % (num(p[0]), num(p[1])) for p in pts) + "]"


def angle(theta):
    s = ("%.6f" % math.remainder(theta, 2 * math.pi)).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def pose(p):
    return "[%s, %s, %s]" % (num(p[0]), num(p[1]), angle(p[2]))


def blocks(xs, ys):
    """Rectangles [xs[i], xs[i+1]] x [ys[j], ys[j+1]] for the given index pairs (CCW)."""
    return [[(x0, y0), (x1, y0), (x1, y1), (x0, y1)] for (x0, x1) in xs for (y0, y1) in ys]


HEADING = {"W": 0.0, "S": math.pi / 2, "E": math.pi, "N": -math.pi / 2}  # heading of traffic coming from
TURN = {"straight": 0.0, "left": math.pi / 2, "right": -math.pi / 2}


class Cross:
    """A four-way cross with its box centred at `centre` in a builder's map."""

    def __init__(self, builder, centre):
        self.b = builder
        self.c = centre

    def lane(self, theta):
        return road_lane(self.c, theta)

    def entry(self, theta):
        return self.lane(theta).param(self.c) - HALF_ROAD

    def add(self, approach, move, then=()):
        """Robot from `approach` (W, S, E, N) making `move`; `then` continues through more crosses as
        (cross, move) pairs."""
        theta = HEADING[approach]
        lanes = [self.lane(theta)]
        radii = []
        for cross, m in ((self, move),) + tuple(then):
            nxt = theta + TURN[m]
            if m != "straight":
                lanes.append(cross.lane(nxt))
                radii.append(LEFT_RADIUS if m == "left" else RIGHT_RADIUS)
            theta = nxt
        self.b.robot((self.c, approach), self.entry(HEADING[approach]), lanes, radii)


def cross_map(size):
    c = size / 2
    lo, hi = c - HALF_ROAD, c + HALF_ROAD
    return blocks([(0, lo), (hi, size)], [(0, lo), (hi, size)])


# The paper's instances 1..9 add robots in this order (approach, move): a mix of straight, left and
# right turns; from 3 robots on, paths cross at the centre.
PAPER_ORDER = [("W", "straight"), ("S", "straight"), ("E", "left"), ("N", "right"), ("W", "left"),
               ("S", "right"), ("E", "straight"), ("N", "straight"), ("W", "right"), ("S", "left")]


def describe_moves(moves):
    counts = {m: sum(1 for _, x in moves if x == m) for m in ("straight", "left", "right")}
    return ", ".join("%d %s" % (n, m) for m, n in counts.items() if n)


def paper(k):
    size = 60
    b = Builder("paper-%d" % k, "", size, cross_map(size))
    cross = Cross(b, (size / 2, size / 2))
    moves = PAPER_ORDER[:k + 1]
    for approach, move in moves:
        cross.add(approach, move)
    b.description = ("paper instance %d: four-way cross, 60 x 60 map, %d robots (%s)"
                     % (k, k + 1, describe_moves(moves)))
    return b


def large_cross():
    size = 100
    b = Builder("cross-24", "", size, cross_map(size))
    cross = Cross(b, (size / 2, size / 2))
    moves = []
    for k in range(6):
        for a, approach in enumerate("WSEN"):
            move = ("straight", "left", "right")[(k + a) % 3]
            moves.append((approach, move))
            cross.add(approach, move)
    b.description = ("large four-way cross, 100 x 100 map, 24 robots in queues of 6 (%s)" % describe_moves(moves))
    return b


def t_junction():
    size = 60
    c = size / 2
    lo, hi = c - HALF_ROAD, c + HALF_ROAD
    obstacles = blocks([(0, lo), (hi, size)], [(0, lo)]) + [[(0, hi), (size, hi), (size, size), (0, size)]]
    b = Builder("tjunction-6", "", size, obstacles)
    cross = Cross(b, (c, c))
    moves = [("W", "straight"), ("E", "left"), ("S", "left"), ("W", "right"), ("E", "straight"), ("S", "right")]
    for approach, move in moves:
        cross.add(approach, move)
    b.description = "T-junction (no north arm), 60 x 60 map, 6 robots (%s)" % describe_moves(moves)
    return b


def y_merge():
    """Two one-way branches from the west merge into a one-lane trunk going east."""
    size = 60
    merge = (30.0, 30.0)
    half_lane = LANE_OFFSET
    upper = Lane((0.0, 50.0), math.atan2(merge[1] - 50.0, merge[0]))
    lower = Lane((0.0, 10.0), math.atan2(merge[1] - 10.0, merge[0]))
    trunk = Lane(merge, 0.0)

    def offset(lane, d):  # the lane's line shifted d to its left
        u = unit(lane.theta)
        return Lane(add(lane.point, (-u[1], u[0]), d), lane.theta)

    def y_at_x(lane, x):
        u = unit(lane.theta)
        return lane.point[1] + (x - lane.point[0]) * u[1] / u[0]

    def x_at_y(lane, y):
        u = unit(lane.theta)
        return lane.point[0] + (y - lane.point[1]) * u[0] / u[1]

    up_out, up_in = offset(upper, half_lane), offset(upper, -half_lane)
    lo_out, lo_in = offset(lower, -half_lane), offset(lower, half_lane)
    top = merge[1] + half_lane
    bottom = merge[1] - half_lane
    obstacles = [
        [(0.0, y_at_x(up_out, 0.0)), (x_at_y(up_out, top), top), (size, top), (size, size), (0.0, size)],
        [(0.0, 0.0), (size, 0.0), (size, bottom), (x_at_y(lo_out, bottom), bottom), (0.0, y_at_x(lo_out, 0.0))],
        [(0.0, y_at_x(lo_in, 0.0)), (x_at_y(up_in, merge[1]), merge[1]), (0.0, y_at_x(up_in, 0.0))],
    ]
    b = Builder("ymerge-6", "Y-merge: two one-way branches into a one-lane trunk, 60 x 60 map, 6 robots",
                size, obstacles)
    merge_radius = 12.0
    for k in range(3):
        for lane in (upper, lower):
            b.robot(lane.key(), lane.param(merge) - 6.0 + ROBOT_LENGTH / 2 + 0.4, [lane, trunk], [merge_radius])
    return b


def double_cross():
    width, height = 100, 60
    c = height / 2
    xs = (30.0, 70.0)
    obstacles = blocks([(0, xs[0] - HALF_ROAD), (xs[0] + HALF_ROAD, xs[1] - HALF_ROAD), (xs[1] + HALF_ROAD, width)],
                       [(0, c - HALF_ROAD), (c + HALF_ROAD, height)])
    b = Builder("double-cross-8", "", (width, height), obstacles)
    left, right = Cross(b, (xs[0], c)), Cross(b, (xs[1], c))
    left.add("W", "straight", [(right, "straight")])
    right.add("E", "straight", [(left, "straight")])
    left.add("S", "right", [(right, "straight")])
    right.add("N", "right", [(left, "straight")])
    right.add("S", "straight")
    left.add("N", "left", [(right, "right")])
    left.add("W", "left")
    right.add("E", "left")
    b.description = "two crosses side by side on one road, 100 x 60 map, 8 robots, through traffic and turns"
    return b


def bottleneck():
    """A two-lane road narrowed to one 1.4-wide passage: robots from both sides must take turns."""
    size = 60
    lo, hi = 24.0, 36.0
    p0, p1 = 22.0, 38.0
    half_passage = 0.7
    c = size / 2
    obstacles = [[(0, 0), (size, 0), (size, lo), (0, lo)], [(0, hi), (size, hi), (size, size), (0, size)],
                 [(p0, lo), (p1, lo), (p1, c - half_passage), (p0, c - half_passage)],
                 [(p0, c + half_passage), (p1, c + half_passage), (p1, hi), (p0, hi)]]
    b = Builder("bottleneck-4", "one-lane bottleneck (1.4 wide, 16 long) on a two-lane road, 60 x 60 map, "
                "4 robots from both sides", size, obstacles)
    east = road_lane((c, c), 0.0)
    west = road_lane((c, c), math.pi)
    radius = 8.0
    for k in range(2):
        for lane, sign in ((east, 1.0), (west, -1.0)):
            # Lane -> diagonal to the passage centreline -> passage -> diagonal -> lane.
            shift_in = Lane((c - sign * 18.0, lane.point[1]), math.atan2(c - lane.point[1], sign * 6.0))
            passage = Lane((c, c), lane.theta)
            shift_out = Lane((c + sign * 18.0, lane.point[1]), math.atan2(lane.point[1] - c, sign * 6.0))
            turn = abs(math.remainder(shift_in.theta - lane.theta, 2 * math.pi))
            entry = lane.param((c - sign * 18.0, lane.point[1])) - radius * math.tan(turn / 2)
            b.robot(lane.key(), entry + ROBOT_LENGTH / 2 + 0.4, [lane, shift_in, passage, shift_out, lane],
                    [radius] * 4)
    return b


def plaza():
    """An open square with four pillars and no references: the loader plans them (OMPL)."""
    size = 40
    obstacles = blocks([(8, 14), (26, 32)], [(8, 14), (26, 32)])
    b = Builder("plaza-4", "open plaza with four pillars, 40 x 40 map, 4 robots turning left, references planned by the loader",
                size, obstacles)
    b.pose_robot((3.0, 20.0, 0.0), (20.0, 37.0, math.pi / 2))
    b.pose_robot((20.0, 3.0, math.pi / 2), (37.0, 20.0, 0.0))
    b.pose_robot((37.0, 23.0, math.pi), (23.0, 3.0, -math.pi / 2))
    b.pose_robot((17.0, 37.0, -math.pi / 2), (3.0, 17.0, math.pi))
    return b


def main():
    directory = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    suite = [paper(k) for k in range(1, 10)] + [t_junction(), y_merge(), double_cross(), bottleneck(),
                                               large_cross(), plaza()]
    for b in suite:
        b.write(directory)
    with open(os.path.join(directory, "suite.txt"), "w") as f:
        f.write("# Suite order of the built-in scenarios (written by generate.py).\n")
        f.write("".join(b.name + "\n" for b in suite))


if __name__ == "__main__":
    main()
