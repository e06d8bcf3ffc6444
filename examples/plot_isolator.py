"""
A standing worker on an isolated platform
=========================================

The calibrated body stands on a 20 kg platform carried by a spring and a damper (an isolator,
``bd.isolator``); ``bd.mount`` joins them by signal name into one python-control system with the
floor's acceleration ``a_floor`` as its input. The head's transmissibility from the floor (unit 1)
with the isolator is drawn against the body standing on the floor itself.
"""

import matplotlib.pyplot as plt
import numpy as np

import biodyn_ctrl as bd

body = bd.calibrated_model()
freqs_hz = np.geomspace(0.5, 80.0, 1500)
on_floor = bd.transmissibility(body, freqs_hz, to="head").amplitude("a_head")

fig, ax = plt.subplots(figsize=(7.5, 4.2), layout="constrained")
ax.loglog(freqs_hz, on_floor, "k-", lw=1.5, label="on the floor")
for f_iso, zeta in ((3.0, 0.1), (3.0, 0.3)):
    total = 20.0 + body.total_mass  # kg on the isolator spring
    k = total * (2 * np.pi * f_iso) ** 2
    c = 2 * zeta * np.sqrt(k * total)
    mounted = bd.mount(body, bd.isolator(20.0, k, c))
    head = bd.frequency_response(mounted, freqs_hz, outputs="a_head")
    ax.loglog(freqs_hz, head.amplitude("a_head"), label=f"isolator {f_iso:g} Hz, ζ = {zeta:g}")
ax.axhline(1.0, color="0.5", lw=0.8)
ax.set_xlabel("frequency (Hz)")
ax.set_ylabel("head transmissibility |a_head / a_floor| (1)")
ax.set_title("Calibrated standing body: isolation from floor vibration")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
