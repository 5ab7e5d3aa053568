"""examples/python/tutorial.py runs as written and makes its pictures."""
import os
import subprocess
import sys


def test_tutorial_runs(source_dir, tmp_path):
    script = os.path.join(source_dir, "examples", "python", "tutorial.py")
    run = subprocess.run([sys.executable, script], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "compile error:" in run.stdout and "'brightness'" in run.stdout
    for name in ("clouds", "tiled", "marble", "spots", "torus", "stone"):
        assert (tmp_path / f"tutorial_{name}.png").stat().st_size > 1000
