"""
A seated worker on a suspension seat
====================================

The calibrated seated body (``bd.calibrated_model(posture="seated")``: the thesis's segments
sitting, fitted to the ISO 5982:2001 seat-to-head transmissibility and Fairley & Griffin's
apparent mass) sits on a seat with a cushion (60 kN/m, 600 N·s/m, 3 kg) on a suspension
(15 kg, 12 kN/m, 800 N·s/m); these seat values are illustrative, not a published seat.
``bd.mount`` joins body and seat into one system driven by the floor's acceleration, and
``bd.seat_value`` gives its SEAT value (ISO 10326-1, the Wk-weighted seat over floor) for a
stated floor spectrum: 1 m/s² r.m.s., flat from 0.5 to 80 Hz (``bd.flat_psd``). Drawn: the
transmissibility from the floor to the seat surface and to the head, with the seat and on a
rigid seat, and the SEAT value of each.
"""

import matplotlib.pyplot as plt
import numpy as np

import biodyn_ctrl as bd

body = bd.calibrated_model(posture="seated")
seats = {
    "suspension seat": bd.seat(60e3, 600.0, 3.0, suspension=(15.0, 12e3, 800.0)),
    "rigid seat": bd.seat(1e9, 1e4, 1e-3),  # a seat surface bolted to the floor
}
floor = bd.flat_psd(1.0)  # Hz, (m/s^2)^2/Hz: 1 m/s^2 r.m.s., 0.5-80 Hz
freqs_hz = np.linspace(0.5, 20.0, 600)

fig, (surface, head) = plt.subplots(1, 2, figsize=(10.0, 4.2), sharey=True, layout="constrained")
for (name, seat), style in zip(seats.items(), ("-", "--")):
    mounted = bd.mount(body, seat)
    rating = bd.seat_value(mounted, psd=floor)
    response = bd.statespace_response(mounted, freqs_hz)
    label = f"{name}: SEAT {rating.percent:.0f} %"
    surface.plot(freqs_hz, response.amplitude("a_base"), style, lw=2, label=label)
    head.plot(freqs_hz, response.amplitude("a_head"), style, lw=2, label=label)
surface.set_title("floor to seat surface (where ISO 10326-1 measures)")
head.set_title("floor to head")
surface.set_ylabel("transmissibility (1)")
for ax in (surface, head):
    ax.set_xlabel("frequency (Hz)")
    ax.set_xlim(0.0, 20.0)
    ax.set_xticks([0, 5, 10, 15, 20])
    ax.set_ylim(bottom=0.0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
fig.suptitle("Calibrated seated body on a suspension seat (floor: 1 m/s² r.m.s., flat 0.5–80 Hz)")
plt.show()
