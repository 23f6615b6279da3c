# Unitree Go2 quadruped with the camera of the official SaferPath data config (entry `go2`:
# intrinsics for 96x96 images, OpenCV distortion, 0.40 m high, 0.08 m forward, pitched down
# 0.1745 rad = 10 deg). Velocity limits are the official controller's V_MAX = 0.4 m/s and
# W_MAX = 1.0 rad/s (the Go2 itself is faster); body 0.70 m x 0.40 m.
name: go2
footprint: {shape: rectangle, length: 0.70, width: 0.40}
width: 0.4
max_linear_velocity: 0.4
min_linear_velocity: 0.0
max_angular_velocity: 1.0
max_linear_acceleration: 1.0
max_angular_acceleration: 2.0
camera:
  fx: 58.3434
  fy: 58.3434
  cx: 48.4914
  cy: 47.4069
  distortion: [-0.043, 0.042, 0.0007, -0.0016, 0.0]
  image_width: 96
  image_height: 96
  mount_height: 0.40
  x_offset: 0.08
  pitch: 0.1745
