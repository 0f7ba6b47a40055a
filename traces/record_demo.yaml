# A short clean session recorded through the virtual Leap service into
# traces/record_demo.jsonl (scenarios/replay_recording.yaml replays it): a clap to
# engage, both palms 120 mm down (robot -Z) and back, a tracking loss, a clap off.
# 100 Hz and no noise keep the recording small (< 1 MB).
version: 1
rate_hz: 100
duration_s: 3.5
seed: 3
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 0.9, palm_mm: [-150, 200, 0]}
      - {t: 1.3, palm_mm: [-150, 80, 0], ease: smooth}
      - {t: 2.0, palm_mm: [-150, 80, 0]}
      - {t: 2.4, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 0.9, palm_mm: [150, 200, 0]}
      - {t: 1.3, palm_mm: [150, 80, 0], ease: smooth}
      - {t: 2.0, palm_mm: [150, 80, 0]}
      - {t: 2.4, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 0.5, clap: {}}
  - {t: 2.6, lost: both, until: 2.75}
  - {t: 3.1, clap: {}}
