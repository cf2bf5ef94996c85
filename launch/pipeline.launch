<!-- The whole pipeline: camera scorer, point-cloud scorer and reliability markers in one nodelet
     manager (zero copy between them and any driver nodelet loaded into it), the fusion in a manager
     of its own, so that a crash of a scorer never takes the fused output down. Each manager is a
     pipeline_manager: it loads its own nodelets, and respawn="true" brings it back whole after a
     crash (the fusion meanwhile reports blind, never CLEAR). For a robot or a bag: remap the inputs
     with the args. -->
<launch>
  <arg name="image" default="/camera/image_raw" doc="sensor_msgs/Image of the camera"/>
  <arg name="camera_info" default="/camera/camera_info" doc="its sensor_msgs/CameraInfo"/>
  <arg name="points" default="/lidar/points" doc="sensor_msgs/PointCloud2 of the LiDAR or depth camera"/>
  <arg name="base_frame" default="base_link" doc="z-up robot frame: cloud positions, fused position"/>
  <arg name="fusion_params" default="$(find reliability_fusion)/config/fusion.yaml"/>
  <arg name="manager" default="reliability_manager" doc="the scorers' manager (drivers may load into it)"/>
  <arg name="fusion_manager" default="fusion_manager" doc="the fusion's own manager"/>
  <arg name="respawn" default="true" doc="restart a manager (and its nodelets) that died"/>

  <node pkg="reliability_fusion" type="pipeline_manager" name="$(arg manager)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam param="nodelets" subst_value="true">
      - {name: /camera/scorer, type: reliability_fusion/CameraScorerNodelet,
         remap: {image: $(arg image), camera_info: $(arg camera_info), target: /cloud/target}}
      - {name: /cloud/scorer, type: reliability_fusion/CloudScorerNodelet, remap: {points: $(arg points)}}
      - {name: /markers, type: reliability_fusion/ReliabilityMarkersNodelet}
    </rosparam>
  </node>
  <param name="/cloud/scorer/base_frame" value="$(arg base_frame)"/>

  <node pkg="reliability_fusion" type="pipeline_manager" name="$(arg fusion_manager)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam param="nodelets">
      - {name: /fusion, type: reliability_fusion/FusionNodelet}
    </rosparam>
  </node>
  <rosparam ns="fusion" command="load" file="$(arg fusion_params)"/>
  <param name="/fusion/output_frame" value="$(arg base_frame)"/>
</launch>
