# The 3CC kernel over a task of phases takes one strength per worker: an anderson_2007 joint, whose
# strength changes with every step, is refused under it, naming the joint's line.
name: t
task:
  reporting_interval_s: 10
  support: standing
  phases:
    - hold: {duration_s: 20, state: {posture_deg: {right_hip_flexion: 20, right_knee_flexion: 40}}}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
  age_years: {male: {min: 20, max: 65}, female: {min: 20, max: 65}}
joints:
  - label: hip
    joint: right_hip_flexion
    muscle_group: hip/back
    strength: {model: anderson_2007, action: hip_extension}
    fatigue_model: three_compartment_r
workers: 10
seed: 1
