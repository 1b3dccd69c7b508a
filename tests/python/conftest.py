# Shared fixtures of the module's tests: the source tree, the shipped data, and a runner of the
# domain-infer executable (DI_CLI) whose messages the module's exceptions must repeat.
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("DI_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DATA = SOURCE_DIR / "data"
TEST_DATA = SOURCE_DIR / "tests" / "data"


class Cli:
    def __init__(self, path):
        self.path = path

    def run(self, *args, cwd=None):
        """(exit status, stdout, stderr) of `domain-infer ARGS`."""
        r = subprocess.run([self.path, *map(str, args)], capture_output=True, text=True,
                           errors="replace", cwd=cwd, timeout=120)
        return r.returncode, r.stdout, r.stderr

    def outcome(self, *args, cwd=None):
        """(exit status, message): the message is stderr's "error: " line without the prefix,
        None when there is none."""
        status, _, err = self.run(*args, cwd=cwd)
        lines = [line for line in err.splitlines() if line.startswith("error: ")]
        return status, lines[0][len("error: "):] if lines else None

    def error(self, *args, cwd=None):
        """(exit status, message) of a command that must fail with an error."""
        status, message = self.outcome(*args, cwd=cwd)
        assert message is not None, f"no error from domain-infer {args}: status {status}"
        return status, message


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("DI_CLI")
    if not path:
        pytest.fail("DI_CLI must name the domain-infer executable (tests/python/CMakeLists.txt)")
    return Cli(path)
