"""
A Bode plot in three lines
==========================

The head's acceleration per acceleration of the platform under the feet, for the calibrated
standing body, ``bd.calibrated_model()``: the 15-mass body of the 50th-percentile subject with
its stiffness fitted so that its apparent mass peaks in the stated 5–6 Hz band (Matsumoto &
Griffin 2002) -- the standing body to design with (for a seat, ``bd.calibrated_model(posture="seated")``).
Frequencies are in Hz; the default band is the whole-body band of ISO 2631-1, 0.5–80 Hz.
"""

import biodyn_ctrl as bd

body = bd.calibrated_model()  # the standing body to design with, 68.44 kg
fig = bd.bode(body, outputs="a_head")  # platform (a_base) to head, both in m/s²

# %%
# For contrast: the thesis body
# -----------------------------
# ``bd.standing_model()`` is the thesis's body as its equations give it, kept exactly as
# published: a reproduction, not a body to design with. Its dashpots are so weak that its head
# rings at a fundamental near 2 Hz, far below the measured 5–6 Hz, hundreds of times above the
# calibrated body's peak (the amplitude axis is logarithmic).

thesis = bd.standing_model()
fig = bd.bode(body, outputs="a_head")  # a new figure, the thesis body drawn over it
bd.bode(thesis, outputs="a_head", ax=fig.axes)
peaks = {}
for line, model, label in zip(
    fig.axes[0].lines, (body, thesis), ("calibrated standing body", "thesis body (reproduction)")
):
    grid = bd.frequency_grid(0.5, 80.0, points=2000, resolve=model)  # Hz, dense at light modes
    head = bd.transmissibility(model, grid).amplitude("a_head")
    peaks[label] = head.max(), grid[head.argmax()]
    print(f"{label}: head transmissibility peaks at {peaks[label][0]:.3g}, at {peaks[label][1]:.3g} Hz")
    line.set_label(f"{label}: peak {peaks[label][0]:.3g} at {peaks[label][1]:.3g} Hz")
fig.axes[0].legend(fontsize="small")
calibrated, reproduction = peaks["calibrated standing body"], peaks["thesis body (reproduction)"]
assert 5.0 < calibrated[1] < 6.0 and reproduction[1] < 2.5 and reproduction[0] > 100 * calibrated[0]  # the text above
