%YAML:1.0
---
# Logitech C270-class webcam at 640x480, OpenCV calibration-sample dialect.
# Representative values (fixed-focus 4 mm lens, ~60 deg diagonal field of
# view, fx ~ fy ~ 810 px at 640x480, mild barrel/pincushion terms); calibrate
# your own camera and replace this file for flight.
# perch also reads `response_gamma`, the camera's tone curve (absent: 1, a
# linear camera). A webcam's MJPEG output is gamma-encoded, about 2.2: add
# `response_gamma: 2.2` for a real C270 (or pass --response-gamma), so that
# the corners are refined on linear intensity. The HIL passes its simulated
# camera's curve on the command line instead.
calibration_time: "default"
image_width: 640
image_height: 480
flags: 0
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 812.4, 0., 321.7, 0., 810.9, 238.6, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0.041, -0.185, 0.0008, -0.0006, 0.12 ]
avg_reprojection_error: 0.0
