<?xml version="1.0"?>
<opencv_storage>
<aruco_bc_nmarkers>2</aruco_bc_nmarkers>
<aruco_bc_mInfoType>1</aruco_bc_mInfoType>
<aruco_bc_markers>
  <_><id>0</id>
    <corners><_>
        0. 0. 0.</_>
      <_>
        3.4000000000000002e-02 0. 0.</_>
      <_>
        3.4000000000000002e-02 3.4000000000000002e-02 0.</_>
      <_>
        0. 3.4000000000000002e-02 0.</_></corners></_>
  <_><id>4</id>
    <corners><_>
        3.4000000000000002e-02 0. 0.</_>
      <_>
        6.8000000000000005e-02 0. 0.</_>
      <_>
        6.8000000000000005e-02 3.4000000000000002e-02 0.</_>
      <_>
        3.4000000000000002e-02 3.4000000000000002e-02 0.</_></corners></_></aruco_bc_markers>
</opencv_storage>
