# safety_folded_forearm_table: the trace of `handjog fuzz --traces 300 --seed 7`, run
# 273 (generated, kept verbatim): imitation from a folded arm over the table's edge,
# the hands swinging down and forward with small wrist turns, a shifted right thumb
# (the single-dimension lock, off in imitation), a lost left hand and a NaN burst on
# the right, a clap at 2.147 s ending the motion. Before the whole-body safety
# geometry, link_3 (the forearm) touched the table at t = 1.12 s.
version: 1
rate_hz: 120
duration_s: 4.000
seed: 1926714829
noise: {position_mm: 0.676}
hands:
  left:
    start: {palm_mm: [-110.227, 193.756, -7.640]}
    keyframes:
      - {t: 0.6, palm_mm: [-110.227, 193.756, -7.640]}
      - {t: 1.138, palm_mm: [-69.577, 126.641, 39.626], rpy_deg: [8.588, -4.429, -2.019]}
      - {t: 1.826, palm_mm: [-17.845, 226.999, 22.103], rpy_deg: [4.366, -3.341, 4.868], ease: smooth}
      - {t: 2.551, palm_mm: [-107.311, 74.438, -173.196], rpy_deg: [-9.137, -8.382, -8.354], ease: smooth}
      - {t: 3.170, palm_mm: [27.855, 163.810, -48.655], rpy_deg: [7.316, -3.332, 3.200]}
      - {t: 3.661, palm_mm: [-45.759, 215.362, -84.522], rpy_deg: [40.677, 3.895, -29.254], ease: smooth}
      - {t: 4.000, palm_mm: [-114.923, 207.713, -66.915], rpy_deg: [26.993, -21.473, -1.811], ease: smooth}
  right:
    start: {palm_mm: [119.359, 193.756, -7.640]}
    keyframes:
      - {t: 0.6, palm_mm: [119.359, 193.756, -7.640]}
      - {t: 1.138, palm_mm: [317.046, 126.641, 39.626], rpy_deg: [8.588, -4.429, -2.019]}
      - {t: 1.826, palm_mm: [176.821, 226.999, 22.103], rpy_deg: [4.366, -3.341, 4.868], ease: smooth}
      - {t: 2.551, palm_mm: [243.379, 74.438, -173.196], rpy_deg: [-9.137, -8.382, -8.354]}
      - {t: 3.170, palm_mm: [307.932, 163.810, -48.655], rpy_deg: [7.316, -3.332, 3.200], ease: smooth}
      - {t: 3.661, palm_mm: [354.751, 215.362, -84.522], rpy_deg: [40.677, 3.895, -29.254]}
      - {t: 4.000, palm_mm: [218.223, 207.713, -66.915], rpy_deg: [26.993, -21.473, -1.811], ease: smooth}
events:
  - {t: 0.400, clap: {}}
  - {t: 2.147, clap: {}}
  - {t: 3.242, lost: left, until: 3.594}
  - {t: 2.983, nan: right, until: 3.423}
  - {t: 2.764, thumb_shift: right, until: 3.514}
