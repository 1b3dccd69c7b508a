# Every bad input of the loaders' corpora through the module: each must raise a domain_infer
# exception whose text, location and exit status are the CLI's for the same file (no crash, no
# hang, no other exception).
#
# Corpora: tests/data/pddl/malformed (domains and problems, cases.tsv), the loader regressions of
# tests/data/json/regressions/<loader>/, and damaged copies of the shipped files (cut short, a
# field of the wrong kind, not JSON at all, missing).
import json
import pathlib

import pytest

import domain_infer as di
from conftest import DATA, TEST_DATA

MALFORMED = TEST_DATA / "pddl" / "malformed"
REGRESSIONS = TEST_DATA / "json" / "regressions"
STACKING_DEMO = DATA / "demos" / "stacking-n3-s0.json"


def malformed_cases():
    for line in (MALFORMED / "cases.tsv").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        name, kind, file, *_ = line.split("\t")
        if kind in ("domain", "problem"):
            yield pytest.param(kind, MALFORMED / file, id=name)


def check_same(error, cli_status, cli_message):
    assert str(error) == cli_message
    assert error.message == cli_message
    assert error.exit_status == cli_status
    assert isinstance(error, di.Error)
    if cli_status == 2:
        assert isinstance(error, di.InputError) and isinstance(error, ValueError)
    elif cli_status == 3:
        assert isinstance(error, di.LimitError)
    if error.file is not None:
        assert cli_message.startswith(error.file)


@pytest.mark.parametrize("kind,path", list(malformed_cases()))
def test_malformed_pddl(cli, kind, path):
    base = MALFORMED / "base-domain.pddl"
    if kind == "domain":
        status, message = cli.error("plan", path, MALFORMED / "base-problem.pddl")
        with pytest.raises(di.Error) as caught:
            di.Domain.load(path)
        check_same(caught.value, status, message)
        with pytest.raises(di.Error) as caught:
            di.plan(path, MALFORMED / "base-problem.pddl")
        check_same(caught.value, status, message)
        # The same text without a file: the same message about the name given.
        with pytest.raises(di.Error) as caught:
            di.Domain.parse(path.read_text(), filename=str(path))
        check_same(caught.value, status, message)
    else:
        status, message = cli.error("plan", base, path)
        with pytest.raises(di.Error) as caught:
            di.plan(base, path)
        check_same(caught.value, status, message)
    assert caught.value.line is not None and caught.value.column is not None


# loader -> (the CLI command that reads such a file, given a folder for its outputs; the module's
# call)
LOADERS = {
    "scene": (lambda f, out: ["render", f, "-o", out / "scene.png"], lambda f: di.Scene.load(f)),
    # With a domain file, so that a problem of no task is solved rather than refused by solve.
    "problem": (lambda f, out: ["solve", "--problem", f, "--domain",
                                DATA / "domains" / "stacking.pddl"],
                lambda f: di.Problem.load(f)),
    "demonstration": (lambda f, out: ["abstract", f], lambda f: di.Demonstration.load(f)),
    "scores": (lambda f, out: ["infer", "--demo", STACKING_DEMO, "--task", "stacking",
                               "--validation", 1, "--scores", f],
               lambda f: di.infer([STACKING_DEMO], validation=1, scores=f)),
}


def damaged_copies(text):
    """(name, text) of broken variants of a valid JSON file."""
    yield "empty", ""
    yield "not-json", "this is not JSON"
    yield "a-list", "[1, 2, 3]"
    for fraction in (0.1, 0.5, 0.9):
        yield f"cut-at-{fraction}", text[: int(len(text) * fraction)]
    data = json.loads(text)
    yield "wrong-format", json.dumps({**data, "format": "domain-infer/other@9"})
    for key in list(data)[:6]:
        if key == "format":
            continue
        yield f"without-{key}", json.dumps({k: v for k, v in data.items() if k != key})
        yield f"{key}-a-number", json.dumps({**data, key: 12})


def corpus(folder):
    """(loader, path) of every bad input: the kept regressions, damaged copies, a missing file."""
    folder.mkdir(parents=True, exist_ok=True)
    problem = folder / "problem.json"
    di.generate("stacking", 3, seed=0).save(problem)
    scores = folder / "scores.json"
    scores.write_text(json.dumps(di.predict(demos=[STACKING_DEMO])))
    valid = {"scene": DATA / "scenes" / "tabletop.json", "problem": problem,
             "demonstration": STACKING_DEMO, "scores": scores}
    for loader in LOADERS:
        kept = REGRESSIONS / loader
        for path in sorted(kept.glob("*.json")) if kept.is_dir() else []:
            yield loader, path
        for name, text in damaged_copies(valid[loader].read_text()):
            path = folder / f"{loader}-{name}.json"
            path.write_text(text)
            yield loader, path
        yield loader, folder / f"{loader}-missing.json"


def test_json_loaders(cli, tmp_path):
    refused = 0
    outputs = tmp_path / "outputs"
    outputs.mkdir()
    for loader, path in corpus(tmp_path / "corpus"):
        command, call = LOADERS[loader]
        status, message = cli.outcome(*command(path, outputs))
        if message is None:  # a variant that is still valid (an optional field left out)
            assert status in (0, 1), f"{loader} {path.name}: exit {status} without an error"
            call(path)
            continue
        with pytest.raises(di.Error) as caught:
            call(path)
        assert str(caught.value) == message, f"{loader} {path.name}"
        check_same(caught.value, status, message)
        refused += 1
    assert refused >= 50


def test_errors_carry_fields():
    bad = json.loads(STACKING_DEMO.read_text())
    bad["actions"][0]["first"] = "zero"
    with pytest.raises(di.InputError) as caught:
        di.Demonstration.from_json(json.dumps(bad), source="mine.json")
    e = caught.value
    assert e.file == "mine.json" and e.field is not None and "actions[0]" in e.field
    assert str(e).startswith("mine.json: ")
    assert e.what in str(e)


def test_limits():
    # No result to return: record's solve stopped by its time limit is a LimitError with the CLI's
    # words (exit 3).
    with pytest.raises(di.LimitError) as caught:
        di.record("stacking", 3, seed=0, time_limit=1e-6)
    assert caught.value.exit_status == 3
    assert str(caught.value).startswith("record: the solve of stacking-n3-s0 failed")
    # A search stopped by a budget is a result that says which limit stopped it.
    r = di.infer([STACKING_DEMO], validation=1, time_limit=1e-6,
                 scores=di.predict(demos=[STACKING_DEMO]))
    assert not r.solved and r.limit.startswith("the time limit passed (time_limit=")
