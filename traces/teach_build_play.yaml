# teach_build_play: record a demonstration by gestures as teach_record_play does,
# then build a new action from the menu: Teaching > Build action > the recording,
# the recording again (a repeat), Rest (1 s), Done; then Play > the built action
# (the second of the list: "2026-..." sorts before "build_..."). The built action
# blends back from the recording's end to its start between the repeats.
version: 1
duration_s: 26.0
seed: 7
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 3.0, palm_mm: [-150, 200, 0]}
      - {t: 3.4, palm_mm: [-150, 200, 120], ease: smooth}
      - {t: 4.2, palm_mm: [-150, 200, 120]}
      - {t: 4.6, palm_mm: [-30, 200, 0], ease: smooth}
      - {t: 5.2, palm_mm: [-30, 200, 0]}
      - {t: 5.6, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 3.0, palm_mm: [150, 200, 0]}
      - {t: 3.4, palm_mm: [150, 200, 120], ease: smooth}
      - {t: 4.2, palm_mm: [150, 200, 120]}
      - {t: 4.6, palm_mm: [270, 200, 0], ease: smooth}
      - {t: 5.2, palm_mm: [270, 200, 0]}
      - {t: 5.6, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 0.5, tap: {hand: left, finger: index}}    # main > Teaching
  - {t: 1.0, tap: {hand: left, finger: index}}    # Record: armed
  - {t: 1.5, tap: {hand: right, finger: pinky}}   # back to main
  - {t: 2.0, tap: {hand: left, finger: ring}}     # Linear commandment
  - {t: 2.6, clap: {}}                            # recording starts, motion engaged
  - {t: 6.2, clap: {}}                            # recording ends and is saved
  - {t: 6.8, tap: {hand: right, finger: pinky}}   # back to main
  - {t: 7.3, tap: {hand: left, finger: index}}    # Teaching
  - {t: 7.8, tap: {hand: right, finger: index}}   # Build action: the action list
  - {t: 8.3, tap: {hand: left, finger: index}}    # + the recording
  - {t: 8.8, tap: {hand: left, finger: index}}    # + the recording again
  - {t: 9.3, tap: {hand: right, finger: ring}}    # + rest 1 s
  - {t: 9.8, tap: {hand: right, finger: pinky}}   # Done: composed, validated, saved
  - {t: 10.3, tap: {hand: left, finger: middle}}  # Play: the action list
  - {t: 10.8, tap: {hand: left, finger: middle}}  # its second action: the built one
