#!/usr/bin/env python3
"""cbfstl from Python (docs/performance.md, "Python"): Controller.step at paper size, the
offline monitor over numpy arrays, and the same QP solved by scipy's SLSQP (and cvxpy when it
is importable) in the same process.

    PYTHONPATH=build/release/python python3 bench/python_bench.py [--quick]

Paper size is bench/control_step_bench.cpp's: Omni3, 3 discs and 4 walls, 2 walking people,
the guided user 1.2 m behind (FOV rows), a reach-goal STL row, T = 0.02 s: 15 rows and the
speed cone. The loop is recorded once in closed loop, then replayed: the timed loop is only
`controller.step(t, x, user=..., people=...)` on numpy arrays plus reading `.command`, so the
figure includes the binding (argument conversion, the result object) and Python's loop.
"""

import argparse
import math
import platform
import statistics
import time
import timeit

import numpy as np

import cbfstl

DT = 0.02


def paper_controller():
    robot = cbfstl.Omni3()
    obstacles = {
        "discs": [[4.0, 1.0, 0.5], [7.0, -1.0, 0.6], [10.0, 0.8, 0.4]],
        "segments": [[-2, -3, 18, -3], [18, -3, 18, 3], [18, 3, -2, 3], [-2, 3, -2, -3]],
    }
    goal = cbfstl.ReachGoal([15.0, 0.0], gamma0=0.3 - 15.0 - 0.5, rate=0.05)
    controller = cbfstl.Controller(robot, obstacles=obstacles, barrier=goal,
                                   sampling_period=DT, people={"max_people": 2})
    return robot, controller


def record_loop(steps):
    """A closed loop (the user follows its slot), recorded as the arguments of each step."""
    robot, controller = paper_controller()
    rng = np.random.default_rng(7)
    start = np.column_stack([rng.uniform(0, 16, 2), rng.uniform(-2.5, 2.5, 2),
                             0.2 * rng.uniform(-0.8, 0.8, 2), rng.uniform(-0.8, 0.8, 2),
                             np.full(2, 0.25)])
    x = np.zeros(3)
    user = np.array([-1.2, 0.0])
    args = []
    for k in range(steps):
        t = (k % 1500) * DT
        if k % 1500 == 0:
            x = np.zeros(3)
            user = np.array([-1.2, 0.0])
            controller.reset()
        people = start.copy()
        people[:, :2] += t * start[:, 2:4]
        u_obs = np.array([user[0], user[1], 0.0, 0.0])
        args.append((t, x.copy(), u_obs, people))
        r = controller.step(t, x, user=u_obs, people=people)
        x = robot.integrate(x, r.command, DT)
        slot = x[:2] - 1.2 * np.array([math.cos(x[2]), math.sin(x[2])])
        user = user + DT * 1.5 * (slot - user)
    return args


def bench_step(args, repeats):
    _, controller = paper_controller()
    step = controller.step

    def replay():
        for t, x, user, people in args:
            step(t, x, user=user, people=people).command

    replay()  # warm up
    per_call = [timeit.timeit(replay, number=1) / len(args) * 1e6 for _ in range(repeats)]
    statuses = {}
    for t, x, user, people in args:
        s = step(t, x, user=user, people=people).status
        statuses[s] = statuses.get(s, 0) + 1
    rows = step(*args[10][:2], user=args[10][2], people=args[10][3]).rows
    return per_call, statuses, sum(rows.values())


def bench_monitor(n, repeats):
    t = np.arange(n) * 0.01
    x = np.sin(0.013 * np.arange(n)) + 0.2
    trace = {"time": t, "x": x}
    monitor = cbfstl.OfflineMonitor(cbfstl.parse("always[0,10](eventually[0,2](x > 0))"))
    monitor.evaluate(trace)
    seconds = [timeit.timeit(lambda: monitor.evaluate(trace), number=1) for _ in range(repeats)]
    return [n / s / 1e6 for s in seconds]


def bench_online(n, repeats):
    """OnlineMonitor.push from Python, one sample per call [us per sample]."""
    t = np.arange(n) * 0.01
    x = np.sin(0.013 * np.arange(n)) + 0.2
    spec = cbfstl.parse("always[0,10](eventually[0,2](x > 0))")
    samples = [np.array([v]) for v in x]

    def feed():
        monitor = cbfstl.OnlineMonitor(spec, ["x"])
        push = monitor.push
        for i in range(n):
            push(t[i], samples[i])

    return [timeit.timeit(feed, number=1) / n * 1e6 for _ in range(repeats)]


def slsqp_solve(qp):
    from scipy.optimize import minimize

    H, f, A, b = qp["H"], qp["f"], qp["A"], qp["b"]
    constraints = [{"type": "ineq", "fun": lambda u: A @ u - b, "jac": lambda u: A}]
    for C, c, d in qp["cones"]:
        constraints.append({"type": "ineq",
                            "fun": lambda u, C=C, c=c, d=d: d * d - np.sum((C @ u + c) ** 2),
                            "jac": lambda u, C=C, c=c: -2 * (C @ u + c) @ C})
    bounds = [(lo if np.isfinite(lo) else None, hi if np.isfinite(hi) else None)
              for lo, hi in zip(qp["lower"], qp["upper"])]
    return minimize(lambda u: 0.5 * u @ H @ u + f @ u, np.zeros(len(f)),
                    jac=lambda u: H @ u + f, bounds=bounds, constraints=constraints,
                    method="SLSQP", options={"ftol": 1e-10, "maxiter": 500})


def violation(qp, u):
    worst = [0.0, (qp["b"] - qp["A"] @ u).max(initial=0.0), (qp["lower"] - u).max(),
             (u - qp["upper"]).max()]
    for C, c, d in qp["cones"]:
        worst.append(np.linalg.norm(C @ u + c) - d)
    return max(worst)


def bench_same_qp(args, count):
    """Every `len(args) // count`-th step's QP, solved again by SLSQP (and cvxpy)."""
    _, controller = paper_controller()
    qps = []
    stride = max(1, len(args) // count)
    for k, (t, x, user, people) in enumerate(args):
        controller.step(t, x, user=user, people=people)
        if k % stride == 0:
            qps.append(controller.last_qp())
    slsqp_us, distance, violations, failures = [], [], [], 0
    for qp in qps:
        start = time.perf_counter()
        result = slsqp_solve(qp)
        slsqp_us.append((time.perf_counter() - start) * 1e6)
        failures += 0 if result.success else 1
        distance.append(np.abs(result.x - qp["u"]).max())
        violations.append(violation(qp, result.x))
    out = {"qps": len(qps), "slsqp_us": slsqp_us, "distance": distance,
           "violation": violations, "failures": failures,
           "ours_violation": max(violation(qp, qp["u"]) for qp in qps)}
    try:
        import cvxpy  # noqa: F401
    except ImportError:
        out["cvxpy"] = None
    else:
        out["cvxpy"] = bench_cvxpy(qps)
    return out


def bench_cvxpy(qps):
    import cvxpy as cp

    times = []
    for qp in qps:
        n = len(qp["f"])
        u = cp.Variable(n)
        constraints = [qp["A"] @ u >= qp["b"]]
        for C, c, d in qp["cones"]:
            constraints.append(cp.norm(C @ u + c) <= d)
        finite = np.isfinite(qp["lower"])
        constraints += [u[i] >= qp["lower"][i] for i in np.flatnonzero(finite)]
        finite = np.isfinite(qp["upper"])
        constraints += [u[i] <= qp["upper"][i] for i in np.flatnonzero(finite)]
        problem = cp.Problem(cp.Minimize(0.5 * cp.quad_form(u, qp["H"]) + qp["f"] @ u),
                             constraints)
        start = time.perf_counter()
        problem.solve()
        times.append((time.perf_counter() - start) * 1e6)
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (a smoke test)")
    a = parser.parse_args()
    steps, repeats, samples, qps = (300, 3, 10**5, 10) if a.quick else (3000, 15, 10**6, 200)

    print(f"cbfstl {cbfstl.__version__}, Python {platform.python_version()}, "
          f"numpy {np.__version__}, {platform.machine()}")
    args = record_loop(steps)
    per_call, statuses, rows = bench_step(args, repeats)
    print(f"Controller.step, paper size ({rows} rows + cone), {steps} steps x {repeats}: "
          f"median {statistics.median(per_call):.2f} us/call, "
          f"min {min(per_call):.2f}, max {max(per_call):.2f} (statuses {statuses})")
    rates = bench_monitor(samples, repeats)
    print(f"OfflineMonitor.evaluate, always[0,10](eventually[0,2](x > 0)), {samples} samples: "
          f"median {statistics.median(rates):.1f} M samples/s, min {min(rates):.1f}")
    online = bench_online(samples // 10, repeats)
    print(f"OnlineMonitor.push, same formula, one sample per call: median "
          f"{statistics.median(online):.2f} us/sample, max {max(online):.2f}")
    same = bench_same_qp(args, qps)
    s = same["slsqp_us"]
    print(f"same QP, {same['qps']} of the loop's QPs: scipy SLSQP median "
          f"{statistics.median(s):.0f} us, max {max(s):.0f} us; ratio to Controller.step "
          f"{statistics.median(s) / statistics.median(per_call):.0f}x; SLSQP failures "
          f"{same['failures']}, max |u_slsqp - u| {max(same['distance']):.2g}, "
          f"max SLSQP violation {max(same['violation']):.2g} "
          f"(ours {same['ours_violation']:.2g})")
    if same["cvxpy"] is None:
        print("cvxpy: not importable (not packaged in Debian 12), not measured")
    else:
        c = same["cvxpy"]
        print(f"same QP, cvxpy: median {statistics.median(c):.0f} us, max {max(c):.0f} us")


if __name__ == "__main__":
    main()
