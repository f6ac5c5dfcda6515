# The paper's EADS case (Ma, Chablat, Bennis et al., "Analysis Results for EADS Application Cases -
# Drilling"): drilling holes around a fuselage junction with a 5 kg drill held in both hands, shoulder
# flexion 30 deg and elbow flexion 90 deg, 30 s per hole, evaluated for 180 s (six holes).
name: "drilling with a quote left open
description: >-
  EADS fuselage drilling (Ma et al.): 5 kg drill, half its weight in each hand, shoulder flexion 30 deg,
  elbow flexion 90 deg, held for 180 s; the paper's strength and fatigue-resistance percentiles.
task:
  duration_s: 180
  # "the joint strength is calculated and normalized every 30 seconds" (one hole every 30 s)
  reporting_interval_s: 30
  state:
    posture_deg:
      right_shoulder_flexion: 30
      right_elbow_flexion: 90
      left_shoulder_flexion: 30
      left_elbow_flexion: 90
    # "The weight of the drilling machine is divided by two": 2.5 kg x 9.81 m/s^2 at each hand.
    # The paper's MET table uses the weight only; the 49 N drilling reaction is not in it.
    loads:
      - point: right_hand
        force_n: [0, 0, -24.525]
      - point: left_hand
        force_n: [0, 0, -24.525]
population:
  female_fraction: 0
  # The paper analyses the adult male population around one body, the 50th-percentile man:
  # 3DSSPP's NHANES II medians, 175.9 cm and 78.9 kg (models/anthropometric_population.hpp).
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  # Calibrated strength: the paper's MET table implies these relative loads at the mean strength and
  # these coefficients of variation (models/drilling_calibration.hpp derives them).
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311}
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.0984, cv: 0.2458}
grid:
  strength_sigmas: [-2, -1, 0, 1, 2]
  met_resistance_sigmas: [-1, 0, 1]
  reduction_resistance_sigmas: [0, 1, 2]
workers: 1000000
seed: 20100628
