#!/usr/bin/python3
"""Writes data/demo_scores.csv: the thesis' setting in 560 frames at 15 Hz (docs/method.md section 7).

camera: the RGB-like modality of the thesis' shape: nothing detected (empty cells) for frames
        0-149, unstable (0.3-0.9, uniform) for 150-299, stable and high (0.9 +- 0.02) after 300.
cloud:  the simulated modality, pattern 2, mu_s = llhh, sigma_s = hhll: four phases of 140
        frames with scores ~ N(mu, sigma) clamped to [0, 1].
Deterministic (seed 7). Usage: scripts/make_demo_scores.py > data/demo_scores.csv
"""
import random
import sys

if len(sys.argv) > 1:
    print(__doc__.strip())
    sys.exit(0 if sys.argv[1] in ("-h", "--help") else 2)
rng = random.Random(7)
mu = {"l": 0.25, "m": 0.50, "h": 0.80}
sigma = {"l": 0.03, "m": 0.05, "h": 0.15}
means, stds = "llhh", "hhll"
print("stamp,camera,cloud")
for frame in range(560):
    if frame < 150:
        camera = ""
    elif frame < 300:
        camera = "%.6f" % rng.uniform(0.3, 0.9)
    else:
        camera = "%.6f" % min(1.0, max(0.0, rng.gauss(0.9, 0.02)))
    phase = frame // 140
    cloud = min(1.0, max(0.0, rng.gauss(mu[means[phase]], sigma[stds[phase]])))
    print("%.4f,%s,%.6f" % (frame / 15.0, camera, cloud))
