#!/usr/bin/env python3
"""The layer check: every `#include "layer/..."` in src/ must name a layer its own layer may use.

The table below is the one place the rule lives; docs/architecture.md's layer table shows the same
"uses" column ("A layer may use only the layers above it in this list"):

  | layer       | uses                                                       |
  | core        | fmt, spdlog, nlohmann_json                                 |
  | pddl        | core                                                       |
  | planner     | pddl                                                       |
  | world       | core, Eigen, urdfdom, orocos-kdl, FCL, cairo               |
  | motion      | world, OMPL                                                |
  | physics     | motion, MuJoCo                                             |
  | tamp        | pddl, planner, world, motion, physics                      |
  | tasks       | tamp                                                       |
  | demo        | tamp                                                       |
  | inference   | tamp, demo, planner                                        |
  | learning    | tamp, tasks, demo, inference (Scores, DomainSet), libtorch |
  | experiments | all above, MPI                                             |
  | cli         | all                                                        |
  | python      | all                                                        |

A layer may use what the layers it uses may use (tamp uses pddl, so it may include core/), so the
allowed set is the transitive closure of that column. Third-party libraries are kept where
docs/architecture.md keeps them: libtorch inside learning, OMPL inside motion, FCL and KDL inside
world, MuJoCo inside physics (issue 26: "a physics world, its own layer ..., behind a pimpl like
the other engines").

Usage: check_layers.py [SRC_DIR]       check a tree (default: the src/ beside this script)
       check_layers.py --self-test     check that the check refuses a bad include (a temporary tree)
Exit status 0 when every include is allowed, 1 otherwise (each bad include printed as
file:line: message), 2 on bad usage.
"""

import os
import re
import sys
import tempfile

USES = {
    "core": [],
    "pddl": ["core"],
    "planner": ["pddl"],
    "world": ["core"],
    "motion": ["world"],
    "physics": ["motion"],
    "tamp": ["pddl", "planner", "world", "motion", "physics"],
    "tasks": ["tamp"],
    "demo": ["tamp"],
    "inference": ["tamp", "demo", "planner"],
    "learning": ["tamp", "tasks", "demo", "inference"],
    "experiments": ["core", "pddl", "planner", "world", "motion", "physics", "tamp", "tasks",
                    "demo", "inference", "learning"],
    "cli": ["core", "pddl", "planner", "world", "motion", "physics", "tamp", "tasks", "demo",
            "inference", "learning", "experiments"],
    "python": ["core", "pddl", "planner", "world", "motion", "physics", "tamp", "tasks", "demo",
               "inference", "learning", "experiments", "cli"],
}

# Third-party headers (by the first component of their include path) and the one layer that may
# include them.
CONTAINED = {"torch": "learning", "ATen": "learning", "ompl": "motion", "fcl": "world",
             "kdl": "world", "mujoco": "physics"}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def allowed(layer):
    """The layers `layer` may include: itself and the transitive closure of USES."""
    seen = {layer}
    todo = list(USES[layer])
    while todo:
        used = todo.pop()
        if used not in seen:
            seen.add(used)
            todo.extend(USES[used])
    return seen


def check(src_dir):
    """Returns the violations in src_dir as 'file:line: message' strings."""
    errors = []
    if not os.path.isdir(src_dir):
        return [f"{src_dir}: not a directory"]
    for layer in sorted(os.listdir(src_dir)):
        layer_dir = os.path.join(src_dir, layer)
        if not os.path.isdir(layer_dir):
            continue
        if layer not in USES:
            errors.append(f"{layer_dir}: folder '{layer}' is no layer of the table in "
                          "scripts/check_layers.py (add it there and to docs/architecture.md)")
            continue
        ok = allowed(layer)
        for root, _, files in os.walk(layer_dir):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp", ".hpp", ".cc")):
                    continue
                path = os.path.join(root, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        first = m.group(2).split("/")[0]
                        if m.group(1) == '"' and "/" in m.group(2) and first in USES:
                            if first not in ok:
                                errors.append(
                                    f"{path}:{number}: layer '{layer}' includes "
                                    f"\"{m.group(2)}\" of layer '{first}', which it may not use "
                                    f"(it may use: {', '.join(sorted(ok - {layer})) or 'no layer'})")
                        elif m.group(1) == "<" and first in CONTAINED and CONTAINED[first] != layer:
                            errors.append(f"{path}:{number}: layer '{layer}' includes "
                                          f"<{m.group(2)}>, which only layer "
                                          f"'{CONTAINED[first]}' may include")
    return errors


def self_test():
    """The check passes a tree of allowed includes and refuses each kind of bad one."""
    def tree(files):
        d = tempfile.mkdtemp(prefix="check_layers_")
        for rel, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(d, rel)), exist_ok=True)
            with open(os.path.join(d, rel), "w", encoding="utf-8") as f:
                f.write(text)
        return d

    good = {"core/error.h": "#pragma once\n#include <string>\n",
            "tamp/problem.h": '#include "core/error.h"\n#include "world/scene.h"\n',
            "demo/logical.h": '#include "tamp/problem.h"\n',
            "learning/model.cpp": "#include <torch/torch.h>\n"}
    failures = []
    if check(tree(good)):
        failures.append(f"a tree of allowed includes was refused: {check(tree(good))}")
    bad_cases = {
        "upward include": {"tamp/problem.h": '#include "demo/logical.h"\n'},
        "sideways include": {"tasks/tasks.cpp": '  #  include "demo/logical.h"  // x\n'},
        "contained library": {"cli/main.cpp": "#include <torch/torch.h>\n"},
        "unknown layer": {"newlayer/a.h": "#pragma once\n"},
    }
    for what, files in bad_cases.items():
        errors = check(tree({**good, **files}))
        if len(errors) != 1:
            failures.append(f"{what}: expected one violation, got {errors}")
    for f in failures:
        print("self-test failed:", f)
    if not failures:
        print(f"self-test passed: allowed includes pass; {len(bad_cases)} kinds of bad include "
              "are refused")
    return 1 if failures else 0


def main(argv):
    if len(argv) > 2:
        print(__doc__, file=sys.stderr)
        return 2
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    src_dir = argv[1] if len(argv) == 2 else os.path.join(os.path.dirname(
        os.path.abspath(__file__)), "..", "src")
    errors = check(src_dir)
    for e in errors:
        print(e)
    if errors:
        print(f"layer check: {len(errors)} include(s) against the layer table")
        return 1
    print("layer check: every include in", os.path.normpath(src_dir), "is allowed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
