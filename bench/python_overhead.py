#!/usr/bin/python3
"""The Python module's cost over the same work through the C++ API, measured in one run.

Usage: /usr/bin/python3 bench/python_overhead.py BUILD_DIR [--rounds N] [--plan-reps R]
                                                  [--infer-reps R] [--cpu N] [--json]

Each round runs, for each benchmark, build/api_micro_bench (Google Benchmark: bench/api_bench.cpp,
the calls the module makes) and then the module's calls, A B A B, so that the machine's load falls
on both alike. Each side of each benchmark is a process of its own, as Google Benchmark's filter
makes it for C++ (in one process, the plans timed after an infer share the processor with the
libtorch threads that infer left spinning), and every process runs on the same processor
(--cpu; the two virtual processors of a shared machine need not be equally fast): domain_infer.plan of the shipped 5-block problem (PDDL text in, plan out) and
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


def cpp_median(binary, name, reps):
    """Median seconds per call of one C++ benchmark: {"cpu": s, "wall": s}."""
    r = subprocess.run([binary, f"--benchmark_filter=^{name}(/|$)", "--benchmark_format=json",
                        f"--benchmark_repetitions={reps}",
                        "--benchmark_report_aggregates_only=true"],
                       capture_output=True, text=True, check=True)
    report = json.loads(r.stdout)
    median = next(b for b in report["benchmarks"] if b.get("aggregate_name") == "median")
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[median["time_unit"]]
    return {"cpu": median["cpu_time"] * scale, "wall": median["real_time"] * scale}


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


def python_child(args):
    """The module's side of one benchmark in this process: prints {"cpu": s, "wall": s}."""
    sys.path.insert(0, str(args.build_dir / "python"))
    import domain_infer as di

    data = pathlib.Path(di.data_dir())
    if args.child == "BM_PlanBlocks5":
        domain_text = (data / "pddl/blocksworld/domain.pddl").read_text()
        problem_text = (data / "pddl/blocksworld/p5.pddl").read_text()

        def call():
            assert di.plan(domain_text, problem_text).solved
        call()
        times = python_median(call, args.plan_reps, batch=20)
    else:
        demo = str(data / "demos/stacking-n3-s0.json")

        def call():
            assert di.infer([demo], validation=3).solved
        call()  # loads the estimators' module, as the C++ benchmark's first repetition does
        times = python_median(call, args.infer_reps)
    print(json.dumps(times))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build_dir", type=pathlib.Path)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--plan-reps", type=int, default=1000,
                        help="calls of plan per measurement (each well under a millisecond)")
    parser.add_argument("--infer-reps", type=int, default=5,
                        help="calls of infer per measurement (each a few tens of milliseconds)")
    parser.add_argument("--cpu", type=int, default=0, help="the processor every process runs on")
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--child", choices=["BM_PlanBlocks5", "BM_InferStacking"],
                        help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        python_child(args)
        return
    os.sched_setaffinity(0, {args.cpu})  # inherited by every process started below
    binary = str(args.build_dir / "api_micro_bench")
    rounds = []
    for k in range(args.rounds):
        row = {}
        for name in ("BM_PlanBlocks5", "BM_InferStacking"):
            reps = max(5, args.plan_reps // 20) if name == "BM_PlanBlocks5" else args.infer_reps + 1
            cpp = cpp_median(binary, name, reps)
            child = subprocess.run(
                [sys.executable, __file__, str(args.build_dir), "--child", name,
                 "--plan-reps", str(args.plan_reps), "--infer-reps", str(args.infer_reps)],
                capture_output=True, text=True, check=True)
            py = json.loads(child.stdout)
            row[name] = {clock: {"cpp_s": cpp[clock], "python_s": py[clock],
                                 "ratio": py[clock] / cpp[clock]}
                         for clock in ("cpu", "wall")}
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
