# The calibrated standing body (bd.calibrated_model(), posture="standing"): the thesis's 15-mass
# standing body with a dashpot beside every spring, its damping ratios and the ratio of its arms'
# modulus to the body's taken from the seated calibration, and both moduli multiplied by ONE factor
# fitted to the one number about the standing body that could be read: its apparent mass peaks
# at 5-6 Hz (Matsumoto & Griffin 2002). Format 2 replaces format 1 (one modal damping ratio in
# every mode, a dense damping matrix, fitted to a curve built from two stated numbers).
# biodyn_ctrl/studies/calibration.py reads this file; nothing is fitted at run time.
# tests/studies/test_calibration.py re-runs the fit; tools/make_calibration.py rewrites the
# `fitted:` section (the last one).
biodyn_ctrl_calibration: 2
name: calibrated_standing
posture: standing
model: >-
  standing_model(subject) masses and topology (K1-K16, series rule); eq. 4.6 stiffness with the
  moduli below (the arms' their own); a dashpot beside every spring with the group damping ratios
  below (ratio at 5 Hz, biodyn_ctrl.body.tissue_damping)

carried_over:
  from: calibrated_seated.yaml
  parameters: [elastic_modulus, arm_modulus, tissue_damping_ratio, arm_damping_ratio]
  assumption: >-
    the standing body is made of the seated body's tissues: the same damping ratios (the
    trunk's, tissue_damping_ratio, for the groups neck, spine, pelvis and legs; the arms',
    arm_damping_ratio) and the same ratio of the arms' modulus to the body's; only the stiffness
    differs, by one factor for every segment. The thesis says the fractions of bone and tissue
    behind E change "from one posture to another" (section 4.3.1). NOT checked against any
    standing measurement: no standing curve, peak value or damping ratio could be read. Why one
    factor for all: with the seated moduli kept for some segments no stiffness of the others
    reaches the stated band - stiffening the legs alone leaves the peak below 5 Hz (the upper
    body on the seated spine resonates near 4.4 Hz), stiffening all but the arms leaves it at
    most 4.99 Hz (the hanging arms' own resonance)

targets:
  peak_frequency:
    value: 5.5
    unit: Hz
    band: [5.0, 6.0]
    data_set: matsumoto_griffin_2002_standing
    what: >-
      frequency of the largest modulus of the apparent mass F_base / a_base (platform under the
      feet), the centre of the stated band of the principal resonance of standing people

cannot_claim: >-
  the height and the width of the apparent-mass peak (its 1.47 times the static mass follows from
  the carried-over damping), the damping ratio of any mode, any transmissibility (to the head or
  any segment), anything above about 10 Hz, other postures, vibration magnitudes or people: no
  measured curve of the standing body was read

fit:
  method: >-
    root of (peak frequency - 5.5 Hz) in log10 of the factor (Brent); the peak located on a
    logarithmic grid of 1-20 Hz and refined by bounded golden-section search
  parameters:
    stiffness_factor: {lower: 0.1, upper: 100.0, unit: "1", applies_to: "both moduli of the seated calibration"}
  search: {from: 1.0, to: 20.0, points: 400, spacing: logarithmic, unit: Hz}

# The fit's result (tools/make_calibration.py).
# The modes: control.damp of the state space.
fitted:
  stiffness_factor:
    value: 6.7315526
    unit: '1'
    band_for_5_to_6_hz:
    - 5.31485
    - 8.40022
  moduli_pa:
    elastic_modulus: 10435600.0
    arm_modulus: 4593260.0
  apparent_mass_peak:
    frequency_hz: 5.5
    modulus_kg: 100.653
  oscillatory_modes:
  - natural_frequency_hz: 6.4153
    damping_ratio: 0.4497
  - natural_frequency_hz: 15.87
    damping_ratio: 0.9434
