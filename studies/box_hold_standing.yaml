# A worker stands and holds a 10 kg box in front of the body at about waist height (an illustrative task,
# not from the paper): hips flexed 20 deg, knees 40 deg, ankles dorsiflexed 20 deg (so that the trunk stays
# upright, the feet flat and the ankles under the hips; with straighter knees the ground reaction would pass
# in front of the knee and load its flexors, not the extensors reported here), shoulders flexed 20 deg and
# elbows 70 deg (forearms level), the box's weight half in each hand. The feet carry the body and the box (task.support: standing, models/ground_reaction.hpp),
# so the hip, knee and ankle torques are those of a standing person. Every strength is published: hip
# extension, knee extension and ankle plantarflexion from Anderson, Madigan & Nussbaum 2007 at the posture's
# angles, elbow flexion from Harbo, Brincks & Andersen 2012 at its test angle. The shoulder is not reported:
# no readable source gives a population shoulder-flexion strength (Harbo 2012 has shoulder abduction and
# adduction only), and this study uses published strengths only.
name: box_hold_standing
description: >-
  Standing box hold (illustrative): a 10 kg box held in front at waist height, knees bent 40 deg, for
  120 s; the feet carry the body; Anderson 2007 hip, knee and ankle and Harbo 2012 elbow
  strengths, workforce of both sexes aged 20-65 years.
task:
  duration_s: 120
  reporting_interval_s: 30
  support: standing
  state:
    posture_deg:
      right_hip_flexion: 20
      left_hip_flexion: 20
      right_knee_flexion: 40
      left_knee_flexion: 40
      right_ankle_dorsiflexion: 20
      left_ankle_dorsiflexion: 20
      right_shoulder_flexion: 20
      left_shoulder_flexion: 20
      right_elbow_flexion: 70
      left_elbow_flexion: 70
    # The box's weight, 10 kg × 9.81 m/s², half in each hand.
    loads:
      - point: right_hand
        force_n: [0, 0, -49.05]
      - point: left_hand
        force_n: [0, 0, -49.05]
population:
  # Illustrative mix, as studies/drilling_mixed_workforce.yaml.
  female_fraction: 0.3
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016}
  female: {set: 3dsspp_2016}
  # A workforce of 20 to 65 years, uniform (an assumption for illustration).
  age_years: {male: {min: 20, max: 65}, female: {min: 20, max: 65}}
joints:
  - label: hip
    joint: right_hip_flexion
    muscle_group: hip/back
    strength: {model: anderson_2007, action: hip_extension}
  - label: knee
    joint: right_knee_flexion
    muscle_group: general
    strength: {model: anderson_2007, action: knee_extension}
  - label: ankle
    joint: right_ankle_dorsiflexion
    muscle_group: general
    strength: {model: anderson_2007, action: ankle_plantarflexion}
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: harbo_2012, action: elbow_flexion}
workers: 1000000
seed: 20261217
