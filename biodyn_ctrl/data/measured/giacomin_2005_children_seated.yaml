# Summary numbers only, from the abstract of Giacomin's study of small children (read on an
# abstract-index page). The ISO 5982 apparent-mass peak is quoted here, not read in the standard:
# it is used as a check of the seated body (docs/measurements.md), never as a calibration target.
biodyn_ctrl_measured: 1
name: giacomin_2005_children_seated
kind: summary
quantity: normalised apparent mass (driving point, vertical)
unit: "1"
posture: >-
  seated small children; the adult values quoted for comparison are of adults seated with
  backrest support and, for ISO 5982, without it
direction: vertical (z)
subjects: 8 children of less than 18 kg
excitation: band-limited Gaussian white-noise acceleration, 1-50 Hz, 0.8 and 1.2 m/s^2 (analysis 1-45 Hz)
source: >-
  J. Giacomin, Apparent mass of small children: experimental measurements, Univ. Sheffield,
  doi:10.1080/00140130412331290817. Abstract read; the journal name and year are not shown on
  the page read.
read_at:
  - https://data.zhenzhi.com/details/1/913876977
summary:
  - quantity: frequency of the mean apparent-mass peak, small children
    value: 6.25
    unit: Hz
    stated: "The mean frequency of the apparent mass peak was 6.25 Hz for the small children"
  - quantity: peak of the mean normalised apparent mass, small children
    value: 1.54
    unit: "1"
    stated: "The peak value of the mean, normalized, apparent mass was 1.54 for the children"
  - quantity: peak of the mean normalised apparent mass, adults seated with backrest support (literature)
    value: 1.28
    unit: "1"
    stated: "... and 1.28 for adults seated with backrest support"
  - quantity: lower end of the apparent-mass peak frequencies of adults seated with backrest support (literature)
    value: 6.5
    unit: Hz
    stated: "values between 6.5 - 8.6 Hz for adults seated with backrest support"
  - quantity: upper end of the apparent-mass peak frequencies of adults seated with backrest support (literature)
    value: 8.6
    unit: Hz
    stated: "values between 6.5 - 8.6 Hz for adults seated with backrest support"
  - quantity: ISO 5982 mean normalised apparent-mass modulus peak, adults without backrest
    value: 1.50
    unit: "1"
    stated: "ISO standard 5982, which specifies a mean, normalized, apparent mass modulus peak of 1.50 at a frequency of 4.0 Hz for adults seated without backrest support"
  - quantity: ISO 5982 frequency of that peak
    value: 4.0
    unit: Hz
    stated: "ISO standard 5982, which specifies a mean, normalized, apparent mass modulus peak of 1.50 at a frequency of 4.0 Hz for adults seated without backrest support"
notes: >-
  Small primates (literature, same abstract): peaks at 6.5-8.5 Hz, normalised peaks 1.19-1.45.
