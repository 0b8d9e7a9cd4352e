#!/usr/bin/env python3
"""Writes ARCH-COMP's Platoon benchmark (Makhlouf & Kowalewski 2014; ARCH-COMP AFF since 2017) as
platoon scenarios on the `lti` family: docs/benchmarks-external.md explains the mapping.

    python3 scripts/arch_platoon.py [OUT_DIR]     (default examples/benchmarks)

The benchmark's three followers are AV2..AV4; AV1 is the leader, whose acceleration is the
benchmark's input u (the reference's r'', held by AV1's static law u_1 = r''). Follower k's row of
the connected matrix A_c is its law a_k' = row . x over x = (e1, e1', a1, e2, e2', a2, e3, e3', a3),
e_j the spacing error between AVj and AV(j+1). Each term is written in what AV(k+1) senses and
receives: its own gap to AVk (its range sensor), its own acceleration, and the others' states
relative to its own from their packets. A disconnected mode (the benchmark's A_n: rows 3 and 6 keep
only the follower's own terms, row 9 is unchanged) is a link outage on every link into AV2 and AV3,
with a timeout past which a packet drops out of the law.
"""
import pathlib
import sys

# docs/../shared/spec/BENCHMARKS.md: rows 3, 6, 9 of A_c (the followers' a_k').
ROWS = [
    [1.6050, 4.8680, -3.5754, -0.8198, 0.4270, -0.0450, -0.1942, 0.3626, -0.0946],
    [0.8718, 3.8140, -0.0754, 1.1936, 3.6258, -3.2396, -0.5950, 0.1294, -0.0796],
    [0.7132, 3.5730, -0.0964, 0.8472, 3.2568, -0.0876, 1.2726, 3.0720, -3.1356],
]
N = 4                        # the leader and three followers
COLS = 3 * (N + 1) + 3       # docs/model.md §14
GAP, GAP_RATE = 3 * (N + 1), 3 * (N + 1) + 1
SPACING = 50.0               # m: the desired distance (the benchmark's e is relative to it)
V0 = 30.0                    # m/s: the platoon's initial speed (x(0) = 0: at rest relative)
T_P = 0.01                   # s: the periodic trigger of the networked variant


def own(i, k):
    return 3 * i + k         # AVi's column k (0: q, 1: v, 2: a or u)


def gain_matrix():
    K = [[0.0] * COLS for _ in range(N)]
    K[0][2] = 1.0            # the leader: u_1 = r'' (static)
    for f in range(3):       # follower f + 1 is AV(f + 2)
        i = f + 2
        row = K[i - 1]
        for j in range(3):   # e_j = q_AV(j+1) - q_AV(j+2), and its rate
            front, back = j + 1, j + 2
            c_e, c_v, c_a = ROWS[f][3 * j: 3 * j + 3]
            if back == i:    # its own gap, from its range sensor
                row[GAP] += c_e
                row[GAP_RATE] += c_v
            else:            # relative to its own position: (q_front - q_i) - (q_back - q_i)
                for vehicle, sign in ((front, 1.0), (back, -1.0)):
                    if vehicle != i:
                        row[own(vehicle, 0)] += sign * c_e
                        row[own(vehicle, 1)] += sign * c_v
            # a_j, the acceleration of AV(j + 2): its own, or its applied input from its packets
            row[own(back, 2)] += c_a
    return K


def number(x):
    text = repr(round(float(x), 12))  # a float's repr: the trailing zeros are after its point
    return text.rstrip("0").rstrip(".") if x != 0 else "0"


def scenario(name, outages, comment):
    edges = [{"from": 0, "to": 1}] + [{"from": j, "to": i} for i in range(2, N + 1)
                                      for j in range(1, N + 1) if j != i]
    lines = [f"# {comment}", "# Written by scripts/arch_platoon.py (docs/benchmarks-external.md); do not edit.",
             "base: lti-cacc", f"name: {name}", "duration: 20",
             "reference:",
             "  x:",
             "    p0: 0",
             f"    v0: {number(V0)}",
             "    segments:  # the leader's input u: 0 for 1 s, -9 m/s^2 for 2 s, +1 m/s^2 for 8 s, then 0",
             "      - {kind: hold, duration: 1}",
             f"      - {{kind: ramp, duration: 2, v_end: {number(V0 - 18)}}}",
             f"      - {{kind: ramp, duration: 8, v_end: {number(V0 - 10)}}}",
             "vehicles:"]
    for i in range(N):
        p = number(-SPACING * i)
        lines.append(f"  - {{mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [{p}, 0], v0: [{number(V0)}, 0], "
                     f"p_hat0: [{p}, 0], v_hat0: [{number(V0)}, 0], delta: [{p}, 0]}}")
    lines += ["topology:", "  kind: explicit", "  edges:"]
    lines += [f"    - {{from: {e['from']}, to: {e['to']}}}" for e in edges]
    lines += ["channel: {delay: 0}",
              f"trigger: {{policy: periodic, T_p: {number(T_P)}}}",
              "controller:",
              "  family: lti",
              "  lti:",
              "    K:"]
    lines += ["      - [" + ", ".join(number(x) for x in row) + "]" for row in gain_matrix()]
    lines += ["    rates: [[0, 1, 1, 1]]",
              "    h: 0",
              f"    timeout: {number(1.5 * T_P)}  # a packet older than 1.5 T_p: its link is down",
              "    lateral: 0"]
    lines += ["metrics:", "  min_distance: 5", "  bounds:"]
    for d in (50, 42, 30):
        for k in range(1, 4):
            lines.append(f"    - {{name: BND{d}-e{k}, terms: [{{signal: spacing_error, vehicle: {k + 1}}}], "
                         f"lo: {-d}, start: 0, end: 20}}")
    if outages:
        lines += ["faults:", "  link_outages:"]
        for start, end in outages:
            for i in (2, 3):
                for j in range(1, N + 1):
                    if j != i:
                        lines.append(f"    - {{from: {j}, to: {i}, start: {number(start)}, end: {end}}}")
    return "\n".join(lines) + "\n"


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "examples/benchmarks")
    out.mkdir(parents=True, exist_ok=True)
    text = scenario("arch-plad01", [(5, 10), (15, ".inf")],
                    "ARCH-COMP Platoon PLAD01, the networked variant: connected [0, 5), disconnected "
                    "[5, 10), connected [10, 15), disconnected [15, 20]")
    (out / "arch-plad01.yaml").write_text(text)
    print(f"wrote {out / 'arch-plad01.yaml'}")
    # PLAN01: connected until one loss at an unknown t_b in [10, 20], back within 20 s. The file
    # fixes t_b = 10 and no return; examples/falsify/plan01-bnd30.yaml searches t_b and the
    # loss's length with the leader's input.
    text = scenario("arch-plan01", [(10, ".inf")],
                    "ARCH-COMP Platoon PLAN01, the networked variant: connected until one loss at "
                    "t_b (here 10 s; the falsifier searches it in [10, 20]), disconnected after")
    (out / "arch-plan01.yaml").write_text(text)
    print(f"wrote {out / 'arch-plan01.yaml'}")
    # PLAA01: arbitrary switching, written as four loss windows (every link into AV2 and AV3
    # each) that examples/falsify/plaa01-bnd30.yaml moves freely; the file's own windows are
    # PLAD01's two disconnected ones and two empty-looking ones past the horizon.
    text = scenario("arch-plaa01", [(5, 10), (15, 20), (30, 31), (40, 41)],
                    "ARCH-COMP Platoon PLAA01, the networked variant: arbitrary switching as four "
                    "loss windows (here PLAD01's two, and two past the horizon)")
    (out / "arch-plaa01.yaml").write_text(text)
    print(f"wrote {out / 'arch-plaa01.yaml'}")


if __name__ == "__main__":
    main()
