"""The shared settling scene (data/scenes/settling_10k.yaml) with its particle file, generated
bit for bit by bench/settling/gen_scene.py into a fresh folder; used by the bench scripts."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def settling_scene(prefix="vdem_settling_"):
    """Path of a scene file ready for `vdem bench`/`vdem run`."""
    work = tempfile.mkdtemp(prefix=prefix)
    subprocess.run([sys.executable, os.path.join(ROOT, "bench", "settling", "gen_scene.py"),
                    "10000", "20", "--prefix", os.path.join(work, "scene")], check=True,
                   capture_output=True)
    text = open(os.path.join(ROOT, "data", "scenes", "settling_10k.yaml")).read()
    path = os.path.join(work, "scene.yaml")
    with open(path, "w") as f:
        f.write(text.replace("settling_10k.xyzr", "scene.xyzr"))
    return path
