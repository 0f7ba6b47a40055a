# teach_pick_place: a pick-and-place demonstration taught by gestures, for the
# segmentation test (tests/integration/teach_segment_test.cc). Main menu > Teaching >
# Record (arms), back, Linear commandment; the clap at 2.6 s starts the recording and
# the motion. Approach (hands toward the user: robot +X), pause and grasp (left fist,
# right hand tilted up), carry (hands right: robot +Y), pause and release (left fist,
# right hand tilted down), retreat (hands up: robot +Z); the clap at 12.6 s ends the
# recording. Each move takes the sphere 150 mm from the origin (past the 100 mm dead
# band from 0.245 s into its 0.4 s ramp, back inside 0.155 s into the return ramp),
# so the arm is still from 4.355 to 6.845 s and from 7.955 to 10.445 s.
version: 1
duration_s: 13.0
seed: 23
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 3.0, palm_mm: [-150, 200, 0]}
      - {t: 3.4, palm_mm: [-150, 200, 150], ease: smooth}
      - {t: 4.2, palm_mm: [-150, 200, 150]}
      - {t: 4.6, palm_mm: [-150, 200, 0], ease: smooth}
      - {t: 6.6, palm_mm: [-150, 200, 0]}
      - {t: 7.0, palm_mm: [0, 200, 0], ease: smooth}
      - {t: 7.8, palm_mm: [0, 200, 0]}
      - {t: 8.2, palm_mm: [-150, 200, 0], ease: smooth}
      - {t: 10.2, palm_mm: [-150, 200, 0]}
      - {t: 10.6, palm_mm: [-150, 350, 0], ease: smooth}
      - {t: 11.4, palm_mm: [-150, 350, 0]}
      - {t: 11.8, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 3.0, palm_mm: [150, 200, 0]}
      - {t: 3.4, palm_mm: [150, 200, 150], ease: smooth}
      - {t: 4.2, palm_mm: [150, 200, 150]}
      - {t: 4.6, palm_mm: [150, 200, 0], ease: smooth}
      - {t: 5.0, rpy_deg: [0, 0, 0]}
      - {t: 5.2, rpy_deg: [40, 0, 0]}       # grab: pitch past 0.5 rad at 5.143 s
      - {t: 5.8, rpy_deg: [40, 0, 0]}
      - {t: 6.0, rpy_deg: [0, 0, 0]}
      - {t: 6.6, palm_mm: [150, 200, 0]}
      - {t: 7.0, palm_mm: [300, 200, 0], ease: smooth}
      - {t: 7.8, palm_mm: [300, 200, 0]}
      - {t: 8.2, palm_mm: [150, 200, 0], ease: smooth}
      - {t: 8.6, rpy_deg: [0, 0, 0]}
      - {t: 8.8, rpy_deg: [-40, 0, 0]}      # release: pitch past -0.5 rad at 8.743 s
      - {t: 9.4, rpy_deg: [-40, 0, 0]}
      - {t: 9.6, rpy_deg: [0, 0, 0]}
      - {t: 10.2, palm_mm: [150, 200, 0]}
      - {t: 10.6, palm_mm: [150, 350, 0], ease: smooth}
      - {t: 11.4, palm_mm: [150, 350, 0]}
      - {t: 11.8, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 0.5, tap: {hand: left, finger: index}}    # main > Teaching
  - {t: 1.0, tap: {hand: left, finger: index}}    # Record: armed
  - {t: 1.5, tap: {hand: right, finger: pinky}}   # back to main
  - {t: 2.0, tap: {hand: left, finger: ring}}     # Linear commandment
  - {t: 2.6, clap: {}}                            # recording starts, motion engaged
  - {t: 4.9, fist: left, until: 6.2}              # the grasp
  - {t: 8.5, fist: left, until: 9.8}              # the release
  - {t: 12.6, clap: {}}                           # recording ends and is saved
