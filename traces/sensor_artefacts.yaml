# Every sensor artefact once, for the sanitizer, the parser and the recorder: jitter
# while the right hand is half out of view, spikes, a ghost finger (a chin seen as
# the left index), NaN and absurd frames, a left/right swap, a repeated and a
# reordered frame, and the two wire-only artefacts (a third hand, a cut-off line).
# Both hands hold still, so every change is the artefact's. Seed 11.
version: 1
rate_hz: 200
duration_s: 3.0
seed: 11
hands:
  left:
    start: {palm_mm: [-120, 220, 0]}
  right:
    start: {palm_mm: [120, 220, 0]}
events:
  - {t: 0.2, jitter: {hand: right, sigma_mm: 4}, until: 0.4}
  - {t: 0.5, spikes: {hand: left, count: 3, magnitude_mm: 80}, until: 0.7}
  - {t: 0.8, ghost_finger: {hand: left, finger: index, tip_mm: [-60, 420, 160]}, until: 1.0}
  - {t: 1.1, nan: right}
  - {t: 1.2, absurd: left, until: 1.22}
  - {t: 1.4, swap_hands: {}, until: 1.6}
  - {t: 1.8, duplicate: {}}
  - {t: 1.9, reorder: {}}
  - {t: 2.1, extra_hand: {palm_mm: [0, 300, 120]}, until: 2.13}
  - {t: 2.3, malformed: {}}
