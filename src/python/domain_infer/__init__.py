"""domain-infer from Python: planning domains for task and motion planning, inferred from
demonstrations.

The functions are those of the `domain-infer` executable, over the same C++ code:

    import domain_infer as di
    demo = di.record("stacking", objects=3, seed=0)          # a Demonstration
    result = di.infer([demo], validation=3)                   # Algorithm 1, the shipped estimators
    print(result.pddl)                                        # the inferred domain
    solve = di.solve(di.generate("stacking", 9, seed=3), result.domain)
    print(solve.solved, solve.plan)

Errors are exceptions whose text is the CLI's message (domain_infer.InputError: exit 2,
LimitError: exit 3, NotSolvedError: exit 1, InternalError: exit 4; all are domain_infer.Error).
"""

import os as _os


def _use_installed_files():
    # An installed package finds the data directory and the estimators' libtorch module beside it
    # (paths written at install time, relative to this folder) unless the environment names them.
    try:
        from . import _install_paths
    except ImportError:
        return  # the build tree: the paths compiled into the module apply
    here = _os.path.dirname(_os.path.abspath(__file__))
    for variable, relative in (("DI_DATA_DIR", _install_paths.DATA_DIR),
                               ("DI_LEARNING_BACKEND", _install_paths.LEARNING_BACKEND)):
        path = _os.path.normpath(_os.path.join(here, relative))
        if not _os.environ.get(variable) and _os.path.exists(path):
            _os.environ[variable] = path


_use_installed_files()

from ._core import *  # noqa: E402,F401,F403

__all__ = [name for name in dir() if not name.startswith("_")]
