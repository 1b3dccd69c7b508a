# plan, solve, predict, infer and record against the CLI's answers on the same inputs.
import json
import os
import pathlib
import signal
import threading
import time

import numpy as np
import pytest

import domain_infer as di
from conftest import DATA, TEST_DATA

BLOCKS = DATA / "pddl" / "blocksworld"
STACKING_DEMO = DATA / "demos" / "stacking-n3-s0.json"


def test_plan_text_and_files_match_the_cli(cli):
    status, out, _ = cli.run("plan", BLOCKS / "domain.pddl", BLOCKS / "p5.pddl", "--json")
    assert status == 0
    expected = json.loads(out)
    from_files = di.plan(BLOCKS / "domain.pddl", BLOCKS / "p5.pddl")
    from_text = di.plan((BLOCKS / "domain.pddl").read_text(), (BLOCKS / "p5.pddl").read_text())
    with_domain = di.plan(di.Domain.load(BLOCKS / "domain.pddl"), BLOCKS / "p5.pddl")
    for r in (from_files, from_text, with_domain):
        assert r.solved and r.status == "solved" and not r.limit_hit
        assert r.plan == expected["plan"]
        assert r.stats.expanded == expected["expanded"]
        assert r.plan_text.count("\n") == len(r.plan)


def test_plan_outcomes_and_bad_arguments():
    domain, problem = TEST_DATA / "pddl" / "blocks.pddl", TEST_DATA / "pddl" / "blocks-3.pddl"
    optimal = di.plan(domain, problem, search="astar", heuristic="hmax")
    assert optimal.solved
    stopped = di.plan(domain, problem, search="astar", max_expansions=0)
    assert not stopped.solved and stopped.limit_hit and stopped.status == "expansion limit"
    with pytest.raises(di.InputError, match="give search='astar' too"):
        di.plan(domain, problem, heuristic="hmax")
    with pytest.raises(di.InputError, match="time_limit"):
        di.plan(domain, problem, time_limit=0)
    with pytest.raises(di.InputError):
        di.plan(domain, problem, search="dfs")


def test_solve_matches_the_cli(cli):
    status, out, _ = cli.run("solve", "--task", "stacking", "--objects", 3, "--seed", 1, "--json")
    assert status == 0
    expected = json.loads(out)
    r = di.solve(di.generate("stacking", 3, seed=1), seed=1, keep_trajectory=True)
    assert r.solved and r.reason is None
    assert r.plan == expected["plan"]
    assert r.motion_queries == expected["motion_queries"]
    assert len(r.steps) == len(r.plan)
    for step in r.steps:
        assert step.trajectory.ndim == 2 and step.trajectory.shape[1] == 8
        assert np.isfinite(step.trajectory).all()
    # The first move starts where the robot starts.
    assert np.allclose(r.steps[0].trajectory[0, :7], r.steps[0].before.robot_joints)


def test_solve_with_a_given_plan_and_an_inexpressive_domain():
    problem = di.generate("stacking", 2, seed=0)
    planned = di.solve(problem)
    assert planned.solved
    executed = di.solve(problem, plan="\n".join(planned.plan))
    assert executed.solved and executed.plan == planned.plan
    refused = di.solve(problem, plan="\n".join(reversed(planned.plan)))
    assert not refused.solved and refused.reason
    with pytest.raises(di.InputError, match="replans applies to planning"):
        di.solve(problem, plan=planned.plan[0], replans=1)
    with pytest.raises(di.InputError, match="not in the vocabulary|unknown"):
        di.solve(problem, (TEST_DATA / "pddl" / "blocks.pddl").read_text())


def test_predict_matches_the_cli(cli):
    status, out, _ = cli.run("predict", "--demo", STACKING_DEMO, "--json")
    assert status == 0
    expected = json.loads(out)
    ours = di.predict(demos=[STACKING_DEMO])
    assert ours.keys() == expected.keys()
    for kind in ("predicates", "actions"):
        assert ours[kind].keys() == expected[kind].keys()
        for name, value in expected[kind].items():
            assert ours[kind][name] == pytest.approx(value, abs=1e-6)
    from_problem = di.predict(problem=di.generate("stacking", 3, seed=0))
    assert set(from_problem["predicates"]) == set(expected["predicates"])
    with pytest.raises(di.InputError, match="either demos"):
        di.predict()


def oracle_scores():
    """Scores that favour the oracle domain's elements (as --scores-from-oracle without noise)."""
    oracle = di.Domain.oracle("stacking")
    chosen = {p for p, _ in oracle.predicates} | {a["name"] for a in oracle.actions}
    every = di.predict(problem=di.generate("stacking", 3, seed=0))
    return {kind: {name: (0.9 if name in chosen else 0.1) for name in every[kind]}
            for kind in ("predicates", "actions")}


def test_infer_matches_the_cli(cli, tmp_path):
    scores = oracle_scores()
    scores_file = tmp_path / "scores.json"
    scores_file.write_text(json.dumps({"format": "domain-infer/scores@1", **scores}))
    status, out, err = cli.run("infer", "--demo", STACKING_DEMO, "--task", "stacking",
                               "--validation", 2, "--scores", scores_file, "--json")
    assert status == 0, err
    expected = json.loads(out)
    from_dict = di.infer([STACKING_DEMO], validation=2, scores=scores)
    from_file = di.infer(di.Demonstration.load(STACKING_DEMO), validation=2,
                         scores=pathlib.Path(scores_file), task="stacking")
    calls = []
    from_callable = di.infer([STACKING_DEMO], validation=2,
                             scores=lambda demos: calls.append(demos) or scores)
    assert len(calls) == 1
    for r in (from_dict, from_file, from_callable):
        assert r.solved and r.limit is None and r.failure is None
        assert r.pddl == expected["domain"]
        assert r.predicates == expected["predicates"] and r.actions == expected["actions"]
        assert r.tests == expected["tests"] and r.motion_queries == expected["motion_queries"]
        assert len(r.trace) == expected["tests"]
        assert di.Domain.parse(r.pddl) == r.domain
    report = from_dict.to_json()
    assert report["scores_source"]["kind"] == "dict"
    assert report["scores"]["predicates"] == pytest.approx(expected["scores"]["predicates"])


def test_infer_budgets_and_bad_arguments():
    stopped = di.infer([STACKING_DEMO], validation=1, scores=oracle_scores(), max_tests=0)
    assert not stopped.solved
    assert stopped.limit == "the test budget ran out (max_tests=0)"
    with pytest.raises(di.InputError, match="'washing'"):
        di.infer([STACKING_DEMO], task="washing", scores=oracle_scores())
    with pytest.raises(di.InputError, match=r"predicates\.on|predicates"):
        di.infer([STACKING_DEMO], scores={"predicates": {"on": 2.0}, "actions": {}})
    with pytest.raises(di.InputError, match="not both"):
        di.infer([STACKING_DEMO], scores=oracle_scores(), model=DATA / "models" / "relevance.pt")
    with pytest.raises(di.InputError, match="give the demonstrations"):
        di.infer([])
    with pytest.raises(di.InputError):
        di.infer([STACKING_DEMO], method="guess")


def test_record_gives_a_demonstration_the_cli_reads(cli, tmp_path):
    d = di.record("stacking", 2, seed=0, frames_per_action=3)
    assert d.task == "stacking" and len(d.actions) >= 2
    out = tmp_path / "demo.json"
    d.save(out)
    status, _, err = cli.run("abstract", out)
    assert status == 0, err
    with pytest.raises(di.InputError, match="frames_per_action"):
        di.record("stacking", 2, frames_per_action=1)


def test_ctrl_c_stops_a_long_call_and_the_next_call_runs():
    # RIB on ten Hanoi problems takes seconds: the SIGINT 0.3 s in must stop it at its next limit
    # check, as Ctrl-C does the CLI, and the call raise KeyboardInterrupt.
    hanoi = DATA / "demos" / "hanoi-n3-s0.json"
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            di.infer([hanoi], validation=10, method="rib")
    finally:
        timer.cancel()
        timer.join()
    assert di.infer([hanoi], validation=1, method="rib", max_tests=1).limit is not None


def test_ctrl_c_stops_a_long_call_in_a_child_of_fork():
    # The thread that chains the module's handler during long calls does not survive fork: the
    # child's first long call starts its own, so the handler is chained again during the child's
    # long call even when the child has put Python's handler back (the parent's is inherited).
    from domain_infer import _core
    hanoi = DATA / "demos" / "hanoi-n3-s0.json"
    assert di.infer([hanoi], validation=1, method="rib", max_tests=1).limit is not None
    pid = os.fork()
    if pid == 0:
        status = 1
        try:
            signal.signal(signal.SIGINT, signal.default_int_handler)
            chained = []

            def interrupt():
                chained.append(_core._sigint_handler_chained())
                os.kill(os.getpid(), signal.SIGINT)
            timer = threading.Timer(0.3, interrupt)
            timer.start()
            try:
                di.infer([hanoi], validation=10, method="rib")
            except KeyboardInterrupt:
                status = 0 if chained == [True] else 2
            timer.join()
        finally:
            os._exit(status)
    _, status = os.waitpid(pid, 0)
    assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0


def test_ctrl_c_between_calls_is_pythons_keyboard_interrupt_and_does_not_stop_the_next_call():
    # After a long call the module's handler stays chained onto Python's: a SIGINT in Python code
    # is Python's KeyboardInterrupt as before, and the next long call is not stopped by it.
    assert di.plan(BLOCKS / "domain.pddl", BLOCKS / "p5.pddl").solved
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)
    assert di.plan(BLOCKS / "domain.pddl", BLOCKS / "p5.pddl").solved


def test_ctrl_c_stops_a_long_call_under_a_handler_the_user_installed():
    # signal.signal puts Python's handler back in place of the module's: the next long call chains
    # onto it again, so the SIGINT stops the work and the user's handler decides what is raised.
    class Stop(Exception):
        pass

    calls = []

    def handler(signum, frame):
        calls.append(signum)
        raise Stop()

    hanoi = DATA / "demos" / "hanoi-n3-s0.json"
    previous = signal.signal(signal.SIGINT, handler)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    try:
        timer.start()
        with pytest.raises(Stop):
            di.infer([hanoi], validation=10, method="rib")
    finally:
        timer.cancel()
        timer.join()
        signal.signal(signal.SIGINT, previous)
    assert calls == [signal.SIGINT]
