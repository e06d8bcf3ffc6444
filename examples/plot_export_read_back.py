"""
A transfer function exported and read back
==========================================

``bd.export`` writes the chosen channels of a system as JSON, a MATLAB/Octave ``.mat`` file or
CSV; ``bd.read_json`` and ``bd.read_mat`` read them back as python-control systems. Here the
published model's head acceleration per newton at the feet goes to JSON and back, and the two
frequency responses are drawn on top of each other.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import biodyn_ctrl as bd

thesis = bd.thesis_model()
system = thesis.to_statespace(inputs=["F_feet"], outputs=["a_head"])
path = bd.export(system, Path(tempfile.mkdtemp()) / "head.json")
back = bd.read_json(path)

freqs_hz = np.geomspace(0.5, 80.0, 1500)
original = bd.frequency_response(system, freqs_hz).amplitude("a_head")
read_back = bd.frequency_response(back, freqs_hz).amplitude("a_head")
print(f"largest relative difference: {np.max(np.abs(read_back - original) / original):.1e}")

fig, ax = plt.subplots(figsize=(7.0, 4.0), layout="constrained")
ax.loglog(freqs_hz, original, lw=3, alpha=0.5, label="state space")
ax.loglog(freqs_hz, read_back, "k--", lw=1, label=f"read back from {path.name}")
ax.set_xlabel("frequency (Hz)")
ax.set_ylabel("|a_head / F_feet| ((m/s²)/N)")
ax.set_title("Published model: head acceleration per newton at the feet")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
