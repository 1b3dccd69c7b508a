#!/usr/bin/python3
"""The Python module's cost over the same work through the C++ API, measured in one run.

Usage: /usr/bin/python3 bench/python_overhead.py BUILD_DIR [--rounds N] [--plan-reps R]
                                                  [--infer-reps R]

Each round runs build/api_micro_bench (Google Benchmark: bench/api_bench.cpp, the calls the module
makes) and then the module's calls in this process, A B A B, so that the machine's load falls on
both alike: domain_infer.plan of the shipped 5-block problem (PDDL text in, plan out) and
domain_infer.infer of the shipped stacking demonstration (validation=3, the shipped estimators).
Both are timed in processor time of the whole process (Google Benchmark's MeasureProcessCPUTime,
time.process_time), which other processes on a shared machine disturb far less than wall time,
and in wall time. Prints per round the medians and the ratios Python / C++, and at the end the
median ratios over the rounds; with --json one JSON object.
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time


def cpp_medians(binary, plan_reps, infer_reps):
    """Median seconds per call of each C++ benchmark: {name: {"cpu": s, "wall": s}}."""
    out = {}
    for name, reps in (("BM_PlanBlocks5", plan_reps), ("BM_InferStacking", infer_reps)):
        r = subprocess.run([binary, f"--benchmark_filter=^{name}(/|$)", "--benchmark_format=json",
                            f"--benchmark_repetitions={reps}",
                            "--benchmark_report_aggregates_only=true"],
                           capture_output=True, text=True, check=True)
        report = json.loads(r.stdout)
        median = next(b for b in report["benchmarks"] if b.get("aggregate_name") == "median")
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[median["time_unit"]]
        out[name] = {"cpu": median["cpu_time"] * scale, "wall": median["real_time"] * scale}
    return out


def python_median(call, reps, batch=1):
    """Median seconds per call over reps // batch batches of `batch` calls, each batch timed as a
    whole (as Google Benchmark times its iterations: reading the process's processor time is a
    system call of a few microseconds here, too much to read around every short call):
    {"cpu": s, "wall": s}."""
    cpu, wall = [], []
    for _ in range(max(1, reps // batch)):
        start_cpu, start_wall = time.process_time(), time.perf_counter()
        for _ in range(batch):
            call()
        cpu.append((time.process_time() - start_cpu) / batch)
        wall.append((time.perf_counter() - start_wall) / batch)
    return {"cpu": statistics.median(cpu), "wall": statistics.median(wall)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build_dir", type=pathlib.Path)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--plan-reps", type=int, default=300,
                        help="calls of plan per measurement (each a few milliseconds)")
    parser.add_argument("--infer-reps", type=int, default=5,
                        help="calls of infer per measurement (each about a second)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    sys.path.insert(0, str(args.build_dir / "python"))
    import domain_infer as di

    data = pathlib.Path(di.data_dir())
    domain_text = (data / "pddl/blocksworld/domain.pddl").read_text()
    problem_text = (data / "pddl/blocksworld/p5.pddl").read_text()
    demo = str(data / "demos/stacking-n3-s0.json")

    def plan():
        assert di.plan(domain_text, problem_text).solved

    def infer():
        assert di.infer([demo], validation=3).solved

    plan()
    infer()  # loads the estimators' module once, as the C++ benchmark's first repetition does
    binary = str(args.build_dir / "api_micro_bench")
    rounds = []
    for k in range(args.rounds):
        cpp = cpp_medians(binary, max(5, args.plan_reps // 20), args.infer_reps + 1)
        py = {"BM_PlanBlocks5": python_median(plan, args.plan_reps, batch=20),
              "BM_InferStacking": python_median(infer, args.infer_reps)}
        row = {name: {clock: {"cpp_s": cpp[name][clock], "python_s": py[name][clock],
                              "ratio": py[name][clock] / cpp[name][clock]}
                      for clock in ("cpu", "wall")}
               for name in cpp}
        rounds.append(row)
        if not args.json:
            print(f"round {k + 1}: " + "; ".join(
                f"{name[3:]} {clock} C++ {v[clock]['cpp_s'] * 1e3:.3f} ms, Python "
                f"{v[clock]['python_s'] * 1e3:.3f} ms, ratio {v[clock]['ratio']:.3f}"
                for name, v in row.items() for clock in ("cpu", "wall")), flush=True)
    summary = {name: {clock: statistics.median(r[name][clock]["ratio"] for r in rounds)
                      for clock in ("cpu", "wall")}
               for name in rounds[0]}
    if args.json:
        print(json.dumps({"rounds": rounds, "median_ratio": summary}))
    else:
        print("median ratio Python / C++: " + ", ".join(
            f"{name[3:]} {ratio['cpu']:.3f} (processor time), {ratio['wall']:.3f} (wall time)"
            for name, ratio in summary.items()))

if __name__ == "__main__":
    main()
