# Giacomin's (2007) allometric one-degree-of-freedom seated model, as a biodyn_ctrl model file,
# evaluated for the package's preset body mass M = 68.44 kg.
#
# A SECONDARY TRANSCRIPTION: the 2007 paper was not read (nor its abstract). A public program states
# the regressions over 80 one-degree-of-freedom models (primates, small children, older children and
# adults of 6-108 kg), M the total body mass in kg:
#     m1 = 0.6949 M^1.0485 kg,  k1 = 6701.58 M^0.47 N/m,  c1 = 63.45 M^0.74 N s/m,
# "and natural frequency ~ 15.63 M^-0.29" (Hz). At M = 68.44 kg: m1 = 58.377413 kg,
# k1 = 48839.691 N/m, c1 = 1447.3082 N s/m (computed here; bd.published_model(name, body_mass=M)
# rebuilds the model for any M in the range from metadata.regression). The rest of the body,
# M - m1 = 10.062587 kg, is placed on the seat (base_mass) so that the static apparent mass is the
# body mass: WHERE M - m1 GOES IS NOT STATED in what was read. The natural frequency, damping ratio and the transmissibility to m1 (the
# curve the transcriber draws) do not depend on that choice; the apparent mass does.
biodyn_ctrl_model: 1
name: giacomin_2007_allometric
description: >-
  Giacomin's allometric one-degree-of-freedom seated apparent-mass model (a mass m1 on a spring k1
  and a dashpot c1 to the seat) evaluated for a 68.44 kg body; regressions of m1, k1 and c1 on the
  total body mass over 80 models of 6-108 kg (primates, children and adults)
source: >-
  J. Giacomin (2007), International Journal of Industrial Ergonomics 37, 183-195 (citation as given
  by the transcriber; the paper was not read): the allometric regressions as transcribed by
  J.P.R. Avila, "Avaliador de Vibracao Humana" (GRAVI-SH, Dept. of Mechanical Engineering, UFMG),
  doi:10.5281/zenodo.24045956, file iso26315/references.py.
notes: >-
  The transcriber: the model was fitted to the apparent mass of eight children of 5-12 kg seated
  WITH a backrest; the regression coefficients appear only in the paper's Figures 6-10. M - m1 on
  the seat (base_mass) is this file's assumption, not the source's. The transcriber's natural
  frequency "~ 15.63 M^-0.29" is an approximation of the regressions' own sqrt(k1/m1)/(2 pi) =
  15.630 M^-0.2893 Hz (4.603 Hz at 68.44 kg against 4.589 Hz by the approximation).
units: {mass: kg, stiffness: N/m, damping: N s/m}
masses: {m1: 58.37741331037048}
base_mass: 10.06258668962952
springs:
  - [m1, ground, 48839.6909067738, k1]
dampers:
  - [m1, ground, 1447.3082146008257, c1]
metadata:
  posture: seated
  posture_of_the_data: children seated with a backrest (as the transcriber states)
  direction: vertical (z), seat to the sprung mass m1
  degrees_of_freedom: 1
  body_mass_kg: 68.44
  regression:
    m1_kg: {coefficient: 0.6949, exponent: 1.0485}
    k1_N_per_m: {coefficient: 6701.58, exponent: 0.47}
    c1_N_s_per_m: {coefficient: 63.45, exponent: 0.74}
  regression_mass_range_kg: [5.98, 108.0]
  validated_against: >-
    the apparent mass of eight children of 5-12 kg seated with a backrest (the model), and 80
    published models of primates, children and adults of 6-108 kg (the regressions), as the
    transcriber states; the regressions' coefficients, the transcriber says, appear only in the
    paper's Figures 6-10
  checks:
    - quantity: undamped natural frequency by the stated approximation 15.63 M^-0.29
      value: 4.58901
      unit: Hz
      stated: "e frequencia natural ~ 15,63 M^-0,29 (M = 68.44 kg: 4.58901 Hz)"
    - quantity: coefficient of the natural frequency implied by the regressions, sqrt(6701.58/0.6949)/(2 pi)
      value: 15.63
      unit: Hz
      stated: "e frequencia natural ~ 15,63 M^-0,29"
  read_at:
    - "https://github.com/joaoavila2/human-vibration-evaluatorGRAVISH/blob/0094b0bd051dfbdc9c1ddf70f14d32e2e4609983/iso26315/references.py"
