# teach_record_play: teaching mode by gestures only. From the main menu: Teaching >
# Record (arms), back, Linear commandment; the clap starts the recording (and the
# motion), both hands move toward the user (robot forward) then right (robot left)
# and back; the next clap ends the recording (saved as the scenario clock's date and
# time). Back, Teaching > Play > the first action of the list: the arm approaches
# the recording's start and replays it.
version: 1
duration_s: 15.0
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
  - {t: 7.8, tap: {hand: left, finger: middle}}   # Play: the action list
  - {t: 8.3, tap: {hand: left, finger: index}}    # its first action: play it
