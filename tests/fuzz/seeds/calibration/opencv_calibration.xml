<?xml version="1.0"?>
<opencv_storage>
<image_width>640</image_width>
<image_height>480</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    6.5250000000000000e+02 0. 3.4725000000000000e+02 0.
    6.5075000000000000e+02 1.9950000000000000e+02 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -4.3559999999999999e-01 2.7570000000000000e-01
    1.4700000000000000e-04 -1.0950000000000001e-03
    -1.3000000000000000e-01</data></distortion_coefficients>
</opencv_storage>
