# The paper's laboratory validation (Ma, Chablat, Bennis et al., section "Experiment validation"):
# "A total of 40 male industrial workers were asked to simulate the drilling work in a continuous
# operation for 180 seconds." Same posture and loads as studies/drilling.yaml; only the shoulder was
# measured, so only the shoulder is reported.
name: validation_40_workers
description: >-
  Tsinghua laboratory experiment (Ma et al.): 40 male industrial workers simulating the EADS drilling
  hold for 180 s; shoulder fatigue resistance of the sample (mean 1.32 min, SD 0.62 min); simulated
  40-worker cohorts compared with the measured strength reduction and number not sustaining.
task:
  duration_s: 180
  reporting_interval_s: 30
  state:
    posture_deg:
      right_shoulder_flexion: 30
      right_elbow_flexion: 90
      left_shoulder_flexion: 30
      left_elbow_flexion: 90
    # Half the 5 kg drill at each hand, 2.5 kg x 9.81 m/s^2, as in studies/drilling.yaml.
    loads:
      - point: right_hand
        force_n: [0, 0, -24.525]
      - point: left_hand
        force_n: [0, 0, -24.525]
population:
  female_fraction: 0
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    # The drilling study's calibrated shoulder (models/drilling_calibration.hpp): relative load 0.3047
    # at the mean strength, coefficient of variation 0.2311. The paper gives no strength of the sample.
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311}
    # Reading taken (default): mean 1.32 min and SD 0.62 min describe all 40 workers. The paper writes
    # "34 subjects had a shoulder joint fatigue resistance (Mean=1.32, SD=0.62) greater than the
    # average ..., which means that the sample population has a higher fatigue resistance", i.e. it
    # draws its conclusion about the sample population from these figures. The other reading (they
    # describe only the 34 above the paper's shoulder average 0.7562 min) cannot come from a normal
    # law: a normal truncated below at a has SD < mean - a, and 0.62 > 1.32 - 0.7562 = 0.564. The
    # bracketing alternative, every worker above that average, is studies/validation_40_workers_above_average.yaml.
    # Truncated at 0 (m must stay positive; 1.6 % of N(1.32, 0.62) lies below 0).
    fatigue_resistance_min: {mean: 1.32, sd: 0.62, lower: 0}
validation:
  joint: shoulder
  cohort_size: 40
  # Simulated 40-worker cohorts: workers [c*40, (c+1)*40) of the seed's stream form cohort c.
  cohorts: 100000
  measured:
    source: >-
      Ma, Chablat, Bennis et al., section "Experiment validation": reduction 32.0-71.1 %, mean 53.7 %,
      SD 9.1 %; 3 of 40 could not sustain 180 s. The reduction statistics are read as those of the 37
      workers who sustained the hold (a worker who let go has no strength at 180 s to reduce).
    reduction_mean: 0.537
    reduction_sd: 0.9
    reduction_min: 0.320
    reduction_max: 0.711
    not_sustaining: 3
workers: 4000000
seed: 20100628
