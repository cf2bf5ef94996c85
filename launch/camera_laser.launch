<!-- A legacy AMR with a camera and a 2-D safety laser (SICK, Hokuyo) and no 3-D LiDAR: the camera
     and laser scorers, the fusion of [camera, laser] and the reliability markers in one nodelet
     manager; the camera associates its detections with the laser's tracked person. Example:
       roslaunch reliability_fusion camera_laser.launch image:=/usb_cam/image_raw \
         camera_info:=/usb_cam/camera_info scan:=/front_scan fov_min_deg:=-60 fov_max_deg:=60
-->
<launch>
  <arg name="image" default="/camera/image_raw" doc="sensor_msgs/Image of the camera"/>
  <arg name="camera_info" default="/camera/camera_info" doc="its sensor_msgs/CameraInfo"/>
  <arg name="scan" default="/scan" doc="sensor_msgs/LaserScan of the safety laser"/>
  <arg name="base_frame" default="base_link" doc="z-up robot frame (a transform base_frame -> the laser's frame is needed)"/>
  <arg name="fov_min_deg" default="-90" doc="the laser's field for the person: azimuth from x, degrees"/>
  <arg name="fov_max_deg" default="90"/>
  <arg name="fov_range" default="5.0" doc="m: people farther away are tracked but not reported"/>
  <arg name="laser_params" default="$(find reliability_fusion)/config/laser_scorer.yaml"/>
  <arg name="fusion_params" default="$(find reliability_fusion)/config/fusion.yaml"/>

  <include file="$(find reliability_fusion)/launch/pipeline.launch">
    <arg name="image" value="$(arg image)"/>
    <arg name="camera_info" value="$(arg camera_info)"/>
    <arg name="cloud" value="false"/>
    <arg name="scan" value="$(arg scan)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="laser_params" value="$(arg laser_params)"/>
    <arg name="fusion_params" value="$(arg fusion_params)"/>
  </include>
  <param name="/laser/scorer/fov_min_deg" value="$(arg fov_min_deg)"/>
  <param name="/laser/scorer/fov_max_deg" value="$(arg fov_max_deg)"/>
  <param name="/laser/scorer/fov_range" value="$(arg fov_range)"/>
</launch>
