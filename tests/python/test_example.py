# The README's example, end to end: record a demonstration, infer a domain from it with the
# shipped estimators (Algorithm 1, TAMP validation), and solve a 9-object problem with that domain.
import domain_infer as di


def test_record_infer_solve_at_nine_objects():
    demo = di.record("stacking", objects=3, seed=0)
    result = di.infer([demo], validation=3)
    assert result.solved, result.failure
    assert "on" in result.predicates  # the goal's predicate
    bigger = di.generate("stacking", objects=9, seed=3)
    solved = di.solve(bigger, result.domain, seed=3)
    assert solved.solved, solved.reason
    assert len(solved.plan) >= 2
