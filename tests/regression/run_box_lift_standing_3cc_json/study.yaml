# studies/box_lift_standing.yaml (the squat lift every 12 s for 8 h, Anderson 2007 strengths frame by frame)
# with its hip under three_compartment_r and its elbow under three_compartment: a three-compartment joint
# whose strength is anderson_2007 (the hip) beside one of harbo_2012_angle (the elbow) and two Ma joints
# (studies/pipeline/phase_compartment_fatigue.hpp, studies/pipeline/strength_lanes.hpp).
name: box_lift_standing_3cc
description: >-
  Squat box lift (illustrative): a 10 kg box lifted from the floor to waist height every 12 s for 8 h,
  standing; Anderson 2007 hip, knee and ankle strengths at every frame's angle and speed, Harbo 2012
  elbow strength at every frame's elbow angle, workforce of both sexes aged 20-65 years.
task:
  support: standing
  phases:
    - motion: {file: ../../../studies/clips/box_lift.csv}
    # Waiting for the next box: the arms hang, nothing is lifted (recovery under ma_recovery).
    - rest: {duration_s: 6.5}
  cycle: {shift_s: 28800}
  reporting_interval_s: 1800
population:
  # As studies/box_hold_standing.yaml.
  female_fraction: 0.3
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016}
  female: {set: 3dsspp_2016}
  age_years: {male: {min: 20, max: 65}, female: {min: 20, max: 65}}
joints:
  - label: hip
    joint: right_hip_flexion
    muscle_group: hip/back
    strength: {model: anderson_2007, action: hip_extension}
    fatigue_model: three_compartment_r
  - label: knee
    joint: right_knee_flexion
    muscle_group: general
    strength: {model: anderson_2007, action: knee_extension}
    fatigue_model: ma_recovery
  - label: ankle
    joint: right_ankle_dorsiflexion
    muscle_group: general
    strength: {model: anderson_2007, action: ankle_plantarflexion}
    fatigue_model: ma_recovery
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: harbo_2012_angle, action: elbow_flexion}
    fatigue_model: three_compartment
workers: 100000
seed: 20261218
