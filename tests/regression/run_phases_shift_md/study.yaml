# A task of phases for the golden cases (studies/SCHEMA.md, "Tasks over time"): the shipped reach-overhead
# clip (2 kg tool in the hand), a 5 s hold with the arm forward, a 3 s rest, repeated for a 300 s shift.
name: reach_shift
task:
  reporting_interval_s: 60
  phases:
    - motion: {file: ../../motion/data/reach_overhead.csv, sg_window: 9, sg_order: 3}
    - hold:
        duration_s: 5
        state:
          posture_deg: {right_shoulder_flexion: 90, right_elbow_flexion: 10}
          loads:
            - point: right_hand
              force_n: [0, 0, -19.62]
    - rest: {duration_s: 3}
  cycle: {shift_s: 300}
  work_rest_target: {population_share: 0.9, strength_fraction: 0.5}
population:
  female_fraction: 0.3
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
  female: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311, female_ratio: 0.6}
    fatigue_model: ma_recovery
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.0984, cv: 0.2458, female_ratio: 0.6}
workers: 20000
seed: 11
