# The value types: loading and saving demonstrations, problems, scenes and domains (PDDL text in
# and out), their structured views and numpy arrays.
import json

import numpy as np
import pytest

import domain_infer as di
from conftest import DATA, TEST_DATA


def same(a, b):
    """JSON texts that are equal but for the last digits of numbers (poses pass through rotation
    matrices)."""
    def walk(x, y):
        if isinstance(x, float) or isinstance(y, float):
            return x == pytest.approx(y, abs=1e-9)
        if isinstance(x, dict):
            return x.keys() == y.keys() and all(walk(x[k], y[k]) for k in x)
        if isinstance(x, list):
            return len(x) == len(y) and all(walk(u, v) for u, v in zip(x, y))
        return x == y
    return walk(json.loads(a), json.loads(b))


def test_demonstration_round_trip(tmp_path):
    d = di.Demonstration.load(DATA / "demos" / "stacking-n3-s0.json")
    assert d.task == "stacking"
    frames, movable = len(d), sum(1 for o in d.objects if not o[2])
    assert frames > 2 and movable == 3
    assert d.poses.shape == (frames, movable, 7)
    assert d.joints.shape == (frames, 7) and d.gripper.shape == (frames,)
    assert np.all(np.diff(d.times) >= 0)
    # Unit quaternions, in the files' [x, y, z, qx, qy, qz, qw] order.
    assert np.allclose(np.linalg.norm(d.poses[..., 3:], axis=-1), 1.0)
    raw = json.loads((DATA / "demos" / "stacking-n3-s0.json").read_text())
    for f in (0, frames - 1):
        shown = raw["frames"][f]
        for k, (name, _, _) in enumerate(d.objects[:movable]):
            pose = shown["objects"][name]
            assert np.allclose(d.poses[f, k], pose["position"] + pose["quaternion"])
        assert np.allclose(d.joints[f], shown["robot"]["joints"])
        assert d.gripper[f] == pytest.approx(shown["robot"]["gripper"])
        assert d.times[f] == pytest.approx(shown["time"])
    assert [(a[0], a[1], a[2], a[3]) for a in d.actions] == [
        (a["name"], a["args"], a["first"], a["last"]) for a in raw["actions"]]
    out = tmp_path / "demo.json"
    d.save(out)
    again = di.Demonstration.load(out)
    assert same(again.to_json(), d.to_json())
    assert same(di.Demonstration.from_json(d.to_json()).to_json(), d.to_json())


def test_problem_and_scene_round_trip(tmp_path):
    p = di.generate("stacking", 4, seed=2)
    assert p.name == "stacking-n4-s2" and p.task == "stacking"
    assert len(p.objects) == 4 and all(t == "block" for _, t in p.objects)
    assert p.goal and all(g.startswith("(on ") for g in p.goal)
    assert p.scene.body_poses.shape == (4, 7)
    assert p.scene.body_extents.shape == (4, 3) and np.all(p.scene.body_extents > 0)
    assert p.scene.robot_joints.shape == (7,)
    path = tmp_path / "p.json"
    p.save(path)
    q = di.Problem.load(path)
    assert same(q.to_json(), p.to_json())
    assert di.Problem.from_json(p.to_json()).goal == p.goal
    scene_path = tmp_path / "scene.json"
    p.scene.save(scene_path)
    s = di.Scene.load(scene_path)
    assert np.allclose(s.body_poses, p.scene.body_poses)
    assert [b for b, _ in s.bodies] == [b for b, _ in p.scene.bodies]
    assert same(di.Scene.from_json(s.to_json()).to_json(), s.to_json())
    shipped = di.Scene.load(DATA / "scenes" / "tabletop.json")
    assert shipped.body_poses.shape[0] == len(shipped.bodies)


def test_domain_text_in_and_out(tmp_path):
    text = (TEST_DATA / "pddl" / "blocks.pddl").read_text()
    d = di.Domain.parse(text)
    assert d.name == "blocks"
    names = [a["name"] for a in d.actions]
    assert names and all(isinstance(n, str) for n in names)
    pick = d.actions[0]
    assert set(pick) == {"name", "parameters", "precondition", "add", "delete"}
    assert all(p.startswith("?") for p, _ in pick["parameters"])
    assert all(a.startswith("(") for a in pick["precondition"] + pick["add"] + pick["delete"])
    # Canonical text parses back to an equal domain.
    assert di.Domain.parse(d.pddl) == d
    out = tmp_path / "d.pddl"
    d.save(out)
    assert di.Domain.load(out) == d
    assert str(d) == d.pddl
    oracle = di.Domain.oracle("stacking")
    assert {p for p, _ in oracle.predicates} >= {"on", "clear"}
    assert di.Domain.parse(oracle.pddl) == oracle


def test_tasks_match_the_cli(cli):
    status, out, _ = cli.run("tasks", "--json")
    assert status == 0
    listed = json.loads(out)["tasks"]
    ours = di.tasks()
    assert [t["name"] for t in ours] == [t["name"] for t in listed]
    for a, b in zip(ours, listed):
        assert a == b


def test_generate_is_the_cli_generator(cli, tmp_path):
    out = tmp_path / "cli.json"
    status, _, err = cli.run("generate", "--task", "sorting", "--objects", 5, "--seed", 7, "-o", out)
    assert status == 0, err
    assert same(di.generate("sorting", 5, seed=7).to_json(), out.read_text())


@pytest.mark.parametrize("bad", [("nosuchtask", 3), ("stacking", 0), ("stacking", 1000)])
def test_generate_refuses_bad_arguments(bad):
    with pytest.raises(di.InputError):
        di.generate(*bad)
