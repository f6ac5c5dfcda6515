# A worker lifts 10 kg boxes from the floor to a bench at waist height by squatting (an illustrative job, not
# from the paper): one squat lift (studies/clips/box_lift.csv, 5.5 s: squat to the box, grasp, rise with it
# to studies/box_hold_standing.yaml's posture, set it down, stand up) every 12 s, the rest of each cycle spent
# waiting for the next box, for an 8 h shift. The feet carry the body and the box (task.support: standing).
# Every strength is published and follows the lift frame by frame: hip extension, knee extension and ankle
# plantarflexion from Anderson, Madigan & Nussbaum 2007 at each frame's joint angle and angular velocity
# (rising is concentric, so slower strength; squatting is eccentric, given the isometric strength), and
# elbow flexion from Harbo, Brincks & Andersen 2012 with a single-subject shape at each frame's elbow angle.
# Each joint is reported with the action that carries most of the lift (ergopop torques
# studies/clips/box_lift.csv --support standing): the hip and knee extensors throughout; the ankle's
# plantarflexors from the middle of the rise on, while early in the descent, before the trunk leans forward,
# the torque is a dorsiflexion one (up to 28 N.m at the reference body), which is then divided by the
# plantarflexion strength, an approximation this illustrative study accepts.
name: box_lift_standing
description: >-
  Squat box lift (illustrative): a 10 kg box lifted from the floor to waist height every 12 s for 8 h,
  standing; Anderson 2007 hip, knee and ankle strengths at every frame's angle and speed, Harbo 2012
  elbow strength at every frame's elbow angle, workforce of both sexes aged 20-65 years.
task:
  support: standing
  phases:
    - motion: {file: clips/box_lift.csv}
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
    fatigue_model: ma_recovery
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
    fatigue_model: ma_recovery
workers: 100000
seed: 20261218
