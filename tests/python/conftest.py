"""What every test of the Python module shares: the program to compare with, the repository's files."""

import os
import subprocess

import pytest

EXE = os.environ["ERGOPOP_EXE"]
SOURCE_DIR = os.environ["ERGOPOP_SOURCE_DIR"]


def cli(*args, check=True):
    """The program's run: (exit code, standard output bytes, standard error text)."""
    done = subprocess.run([EXE, *args], capture_output=True, check=False)
    if check and done.returncode != 0:
        raise AssertionError(f"ergopop {' '.join(args)} exited {done.returncode}: {done.stderr.decode()}")
    return done.returncode, done.stdout, done.stderr.decode()


def source(*parts):
    return os.path.join(SOURCE_DIR, *parts)


@pytest.fixture
def ergopop():
    import ergopop as module

    return module
