version: 1
duration_s: [3, {
