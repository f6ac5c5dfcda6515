# The assembly line of studies/assembly_line.yaml from a motion-capture recording instead of joint angles:
# the BVH file studies/clips/assembly_cycle.bvh (the same movement, generated as a recording would be,
# scripts/generate_motion_clips.sh), whose joint angles are fitted to its segments (motion/bvh_angle_fit.hpp).
# A recording carries no loads: the study adds the 5 kg part, half in each hand, from the grasp (3 s) to the
# release (11 s). The template for a job of one's own: replace the file, the load and its times.
name: assembly_line_bvh
description: >-
  Assembly line (illustrative) from a BVH recording: pick a 5 kg part, place it overhead, 14 s of work and
  6 s of waiting per 20 s cycle, over an 8 h shift; the part's weight added by the study.
task:
  phases:
    - motion:
        file: clips/assembly_cycle.bvh
        loads:
          - from_s: 3
            to_s: 11
            loads:
              - {point: right_hand, force_n: [0, 0, -24.525]}
              - {point: left_hand, force_n: [0, 0, -24.525]}
    - rest: {duration_s: 6}
  cycle: {shift_s: 28800}
  reporting_interval_s: 1800
  work_rest_target: {population_share: 0.90, strength_fraction: 0.70}
population:
  # An illustrative mix, as studies/drilling_mixed_workforce.yaml.
  female_fraction: 0.3
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016}
  female: {set: 3dsspp_2016}
  # A workforce of 20 to 65 years, uniform (an assumption for illustration).
  age_years: {male: {min: 20, max: 65}, female: {min: 20, max: 65}}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    # No population source gives shoulder-flexion strength: the paper's drilling calibration, 0.3047 at
    # the drilling posture's 19.048 N.m (studies/drilling.yaml), puts the reference man's mean strength at
    # 62.52 N.m; this cycle's peak at the reference body, 23.618 N.m at 7.54 s (ergopop torques), is
    # then 0.3778 of it. female_ratio as studies/drilling_mixed_workforce.yaml.
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3778, cv: 0.2311,
               female_ratio: 0.50}
    fatigue_model: ma_recovery
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    # Harbo, Brincks & Andersen 2012: each worker's elbow-flexion strength from sex, age, stature, mass.
    strength: {model: harbo_2012, action: elbow_flexion}
    fatigue_model: ma_recovery
workers: 100000
seed: 20261216
