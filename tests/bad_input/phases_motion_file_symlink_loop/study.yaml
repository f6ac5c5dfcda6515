  # A motion phase whose clip is a symlink loop: a message, exit 2 (it was a raw filesystem error, exit 1).
name: t
task:
  reporting_interval_s: 10
  phases:
    - motion: {file: clip.csv}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.2}
workers: 10
seed: 1
