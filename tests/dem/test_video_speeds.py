"""scripts/dem_video_speeds.py on a synthetic dem.device trajectory with known answers.

Three magnets, frames every 2 ms: A slides along the camera's wall (y = 0) at 0.4 m/s, B flies
through the middle at 0.2 m/s, C rattles with a period of 4 ms (back where it was every second
frame, so its chord over 2 or 4 frames is zero although |v| is not). The video's chord speed
over k frames must see A and B at their speeds and C at rest; only A is at the wall; a frame
interval other than the video's 2 ms must be refused. Usage: test_video_speeds.py SCRIPT WORKDIR
"""
import importlib.util
import os
import subprocess
import sys

import h5py
import numpy as np

script, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
spec = importlib.util.spec_from_file_location("video", script)
video = importlib.util.module_from_spec(spec)
spec.loader.exec_module(video)

R = 1.18e-3
N_FRAMES = 200


def write(path, dt):
    with h5py.File(path, "w") as f:
        f["radius"] = np.full(3, R)
        for i in range(N_FRAMES):
            t = i * dt
            g = f.create_group(f"frames/{i:06d}")
            g.attrs["time"] = t
            phase = 2 * np.pi * t / 4e-3 + np.pi / 4  # +-0.71e-4 m at alternate frames
            rattle = 1e-4 * np.cos(phase)
            x = np.array([[0.005 + 0.4 * t, R, 0.01],
                          [0.005 + 0.2 * t, 0.0125, 0.02],
                          [0.02 + rattle, 0.0125, 0.03]])
            v = np.array([[0.4, 0, 0], [0.2, 0, 0],
                          [-1e-4 * 2 * np.pi / 4e-3 * np.sin(phase), 0, 0]])
            w = np.array([[0, 300.0, 0], [0, 0, 500.0], [0, 0, 0]])
            g["position"], g["velocity"], g["angular_velocity"] = x, v, w
            g["axis"] = np.tile([0, 0, 1.0], (3, 1))
            g["orientation"] = np.tile([1.0, 0, 0, 0], (3, 1))


failures = []


def check(name, got, want, tol=1e-6):
    if abs(got - want) > tol * max(1.0, abs(want)):
        failures.append(f"{name}: {got} != {want}")


path = os.path.join(work, "synthetic.trajectory.h5")
write(path, 2e-3)
row = video.measure(path, 0.1, 0.5e-3, R)
for k in (2, 4):
    check(f"chord {k}", row[f"chord {k}"], (40 + 20 + 0) / 3, 1e-6)
    check(f"wall chord {k}", row[f"wall chord {k}"], 40.0)
check("wall fraction", row["wall fraction"], 1 / 3)
check("wall |w_y|", row["wall |w_y|"], 300.0)
check("all |w|", row["all |w|"], 800.0 / 3)
# C's speed at every frame is 1e-4 m x 2 pi / 4 ms x sin(pi/4) = 0.111 m/s
rattle_speed = 1e-4 * 2 * np.pi / 4e-3 * np.sqrt(0.5) * 100
check("all |v|", row["all |v|"], (40 + 20 + rattle_speed) / 3, 1e-9)
# over 3 frames C has moved 2 x 0.71e-4 m in 6 ms: 2.36 cm/s
check("chord 3", row["chord 3"], (40 + 20 + 2 * 1e-4 * np.sqrt(0.5) / 6e-3 * 100) / 3, 1e-9)

bad = os.path.join(work, "bad_rate", "fast.trajectory.h5")
os.makedirs(os.path.dirname(bad), exist_ok=True)
write(bad, 1e-3)
r = subprocess.run([sys.executable, script, os.path.dirname(bad)], capture_output=True, text=True)
if r.returncode == 0 or "2 ms" not in r.stderr:
    failures.append(f"a 1 ms frame interval was not refused: rc {r.returncode}, {r.stderr!r}")
r = subprocess.run([sys.executable, script, work], capture_output=True, text=True)
if r.returncode != 0 or "synthetic" not in r.stdout or "549" not in r.stdout:
    failures.append(f"the command line run failed: rc {r.returncode}\n{r.stdout}\n{r.stderr}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("video speeds: ok")
