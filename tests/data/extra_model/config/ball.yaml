# The bouncing ball of tests/test_extra_model.py: its parameters are the declared defaults
# (src/gaitlab/ball/parameters.yaml); a run overrides them here.
ball:
  bounces: 6
  choices:
    - id: g
      text: "g = 9.81 m/s^2."
