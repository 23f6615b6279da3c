# TurtleBot3 (Waffle-size body) with the camera of the official SaferPath data config
# (entry `turtlebot3`: intrinsics for 96x96 images, 0.5 m mount height, no distortion).
# Limits: the TurtleBot3 Waffle's published maxima (0.26 m/s, 1.82 rad/s); accelerations are
# conservative values for a small differential-drive base.
name: turtlebot3
footprint: {shape: circle, radius: 0.15}
width: 0.3                      # robot_width of the data config: the tube width d
max_linear_velocity: 0.26
min_linear_velocity: 0.0
max_angular_velocity: 1.82
max_linear_acceleration: 1.0
max_angular_acceleration: 3.0
# Pixel convention (CameraModel, docs/architecture.md): whole numbers at pixel centres — pixel
# (0, 0) covers [-0.5, 0.5] x [-0.5, 0.5] — and look-ups are bilinear between centres. The official
# code instead floors the projected (u, v) to the pixel whose corner is at the integer (a
# nearest-pixel look-up shifted by half a pixel); these intrinsics are used as the official data
# config gives them, so a point projects to the same (u, v) in both.
camera:
  fx: 51.3
  fy: 91.1
  cx: 48.3
  cy: 48.5
  distortion: [0.0, 0.0, 0.0, 0.0, 0.0]
  image_width: 96
  image_height: 96
  mount_height: 0.5
  x_offset: 0.0
  pitch: 0.0
