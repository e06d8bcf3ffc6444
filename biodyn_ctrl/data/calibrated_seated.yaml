# The calibrated seated body (bd.calibrated_model(posture="seated")): the thesis's 15 segments in
# the sitting posture (bd.seated_model) with two moduli and two tissue damping ratios fitted
# JOINTLY (bd.fit_targets) to two published curves: the ISO 5982:2001 mean seat-to-head
# transmissibility (magnitude and phase) and the normalised seat apparent mass of Fairley &
# Griffin (1989) (their one-degree-of-freedom model). biodyn_ctrl/studies/seated_calibration.py
# reads this file; nothing is fitted at run time. tests/studies/test_seated_calibration.py re-runs
# the fit from the set-up below and must get the fitted values back;
# tools/make_calibration.py rewrites the `fitted:` section (the last one) from a fresh fit.
biodyn_ctrl_calibration: 2
name: calibrated_seated
posture: seated
model: >-
  seated_model(subject, damping="group", footrest="base", backrest=False): the subject's 15
  segments (masses and axes of eqs. 4.3, 4.4 unchanged); springs by eq. 4.6 and the series rule;
  the seat contact 2 S of the lower torso and of the thighs across their diameter, with the
  segments' own modulus; a dashpot beside every spring, its damping ratio at 5 Hz per tissue group

targets:
  seat_to_head_transmissibility:
    data_set: iso5982_2001_seat_to_head
    what: >-
      complex transmissibility from the seat to the head, H(s) of ISO 5982:2001 Annex C (s = j f,
      f in Hz), magnitude and phase, against the model's a_head / a_base
    frequencies: {from: 0.5, to: 20.0, points: 40, spacing: logarithmic, unit: Hz}
    weight: 1.0
  seat_apparent_mass:
    data_set: fairley_griffin_1989_seated
    what: >-
      complex normalised apparent mass at the seat: the model's F_seat / a_base (the force through
      the seat's elements only, as a force plate under the seat reads it; the feet rest on a
      footrest moving with the seat: "legs supported to move in phase with the seat") divided by
      its modulus at 0.5 Hz, against (1 - mu) + mu (1 + 2j zeta r)/(1 - r^2 + 2j zeta r),
      r = 2 pi f/omega0, omega0 = 31.4 rad/s, zeta = 0.475, divided by its modulus at 0.5 Hz
    normalised_at: {value: 0.5, unit: Hz, stated: "normalized ... using the value of apparent mass recorded at 0.5 Hz"}
    sprung_fraction: >-
      mu = m1/(m0 + m1) is NOT stated in the text read; it is fitted as a nuisance parameter (the
      curve's height then follows the model; its shape, omega0 and zeta, is the target). Taking it
      from the ISO 5982 apparent-mass peak instead (1.50 at 4.0 Hz, quoted by Giacomin,
      giacomin_2005_children_seated) would need mu = 1.014 > 1: with zeta = 0.475 even mu = 1
      peaks at 1.491 (at 4.32 Hz)
    frequencies: {from: 0.5, to: 20.0, points: 40, spacing: logarithmic, unit: Hz}
    weight: 0.8

weighting:
  rule: >-
    the apparent-mass target's weight is the largest, in steps of 0.1 from 1, that keeps the
    fitted seat-to-head transmissibility's modulus within 0.05 of the ISO 5982 mean everywhere
    on 0.5-20 Hz: the tolerance the standard's own transfer function keeps to its table
  why: >-
    the two curves are not equally good evidence. The ISO curve is the standard's mean of
    measured data, stated as a function that keeps to its table within 0.05; the apparent-mass
    curve is a one-degree-of-freedom idealisation of one study's mean (60 subjects), with its
    sprung fraction unknown. At equal weights the 15-mass body cannot take both: the
    transmissibility leaves the standard's tolerance. The rule keeps the better-founded curve
    within its own tolerance and gives the other as much weight as that allows. It is a choice,
    stated here with what it costs at each weight (the test re-fits them and checks these numbers)
  misfit_by_weight:  # moduli of the curves on 800 points of 0.5-20 Hz (tools/make_calibration.py prints them)
    - {weight: 1.0, seat_to_head_largest: 0.0663, seat_to_head_rms: 0.0388, seat_apparent_mass_rms: 0.0493}
    - {weight: 0.9, seat_to_head_largest: 0.0570, seat_to_head_rms: 0.0346, seat_apparent_mass_rms: 0.0514}
    - {weight: 0.8, seat_to_head_largest: 0.0484, seat_to_head_rms: 0.0306, seat_apparent_mass_rms: 0.0537}

fit:
  method: bd.fit_targets, relative complex residuals of both targets, trust-region reflective, bounded
  parameters:
    elastic_modulus:
      {initial: 1.0832873e+6, lower: 1.0e+5, upper: 1.0e+8, unit: Pa,
       applies_to: "every segment but the arms, and the seat contact (eq. 4.6)"}
    arm_modulus:
      {initial: 1.0832873e+6, lower: 1.0e+5, upper: 1.0e+8, unit: Pa, applies_to: "upper_arm, lower_arm"}
    tissue_damping_ratio:
      {initial: 0.3, lower: 0.0, upper: 2.0, unit: "1",
       applies_to: "groups neck, spine, pelvis (with the seat contact) and legs, at 5 Hz"}
    arm_damping_ratio:
      {initial: 0.3, lower: 0.0, upper: 2.0, unit: "1", applies_to: "group arms, at 5 Hz"}
    sprung_fraction:
      {initial: 0.8, lower: 0.3, upper: 1.0, unit: "1", nuisance: true,
       applies_to: "the Fairley & Griffin target only (mu)"}
  fixed_because: >-
    With eleven candidates free (moduli of the torso, neck, arms, legs and seat contact; damping
    ratios of the neck, spine, pelvis, arms and legs; mu; weight 0.8) the fit reaches a largest
    transmissibility deviation of 0.047, but the Jacobian's condition number is 9.4e3 and six
    parameters are not determined: the legs' modulus (standard error 15 times its value) and
    damping ratio (11 times, near its upper bound 2), the seat-contact modulus (2.7 times), the
    pelvis and neck damping ratios (0.86 and 0.68 times) and the neck modulus (0.57 times)
    (tools/seated_identifiability.py). The legs and feet on a footrest moving with the seat barely
    move relative to it, and the contact lies in series with the spine. So the neck, legs and seat
    contact keep the body's modulus (the thesis's one E for all segments; K17 = 2 S of the lower
    torso, as K15 = 2 S of the foot) and share one tissue damping ratio with the spine; the arms,
    which hang from the shoulders and act as an absorber on the upper torso, keep their own
    modulus and ratio, both well determined (tied to the body's E the transmissibility misses by
    0.23)

# The fit's result (tools/make_calibration.py).
# Standard errors from the Jacobian with the misfit as the noise: how closely the body takes the
# curves' shapes, not a measurement uncertainty. The modes: control.damp of the state space.
fitted:
  elastic_modulus:
    value: 1550246.8
    standard_error: 33100.0
    unit: Pa
  arm_modulus:
    value: 682347.5
    standard_error: 35000.0
    unit: Pa
  tissue_damping_ratio:
    value: 0.35300056
    standard_error: 0.0105
    unit: '1'
  arm_damping_ratio:
    value: 0.29723294
    standard_error: 0.0249
    unit: '1'
  sprung_fraction:
    value: 0.62906328
    standard_error: 0.0105
    unit: '1'
  residual_rms:
    seat_to_head_transmissibility: 0.04696
    seat_apparent_mass: 0.1323
    all: 0.09926
  condition_number: 9.41
  correlation:
    elastic_modulus:
      elastic_modulus: 1.0
      arm_modulus: 0.179
      tissue_damping_ratio: -0.769
      arm_damping_ratio: -0.271
      sprung_fraction: 0.067
    arm_modulus:
      elastic_modulus: 0.179
      arm_modulus: 1.0
      tissue_damping_ratio: -0.077
      arm_damping_ratio: -0.589
      sprung_fraction: 0.1
    tissue_damping_ratio:
      elastic_modulus: -0.769
      arm_modulus: -0.077
      tissue_damping_ratio: 1.0
      arm_damping_ratio: 0.366
      sprung_fraction: -0.304
    arm_damping_ratio:
      elastic_modulus: -0.271
      arm_modulus: -0.589
      tissue_damping_ratio: 0.366
      arm_damping_ratio: 1.0
      sprung_fraction: -0.104
    sprung_fraction:
      elastic_modulus: 0.067
      arm_modulus: 0.1
      tissue_damping_ratio: -0.304
      arm_damping_ratio: -0.104
      sprung_fraction: 1.0
  converged: true
  oscillatory_modes:
  - natural_frequency_hz: 5.0814
    damping_ratio: 0.3262
  - natural_frequency_hz: 6.1167
    damping_ratio: 0.3636
  - natural_frequency_hz: 8.7766
    damping_ratio: 0.5756
  - natural_frequency_hz: 15.206
    damping_ratio: 0.9039
  - natural_frequency_hz: 15.674
    damping_ratio: 0.9465
