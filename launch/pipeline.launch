<!-- The whole pipeline in one nodelet manager: camera scorer, point-cloud scorer, fusion and the
     reliability markers. For a robot or a bag: remap the inputs with the args. -->
<launch>
  <arg name="manager" default="reliability_manager"/>
  <arg name="image" default="/camera/image_raw" doc="sensor_msgs/Image of the camera"/>
  <arg name="camera_info" default="/camera/camera_info" doc="its sensor_msgs/CameraInfo"/>
  <arg name="points" default="/lidar/points" doc="sensor_msgs/PointCloud2 of the LiDAR or depth camera"/>
  <arg name="base_frame" default="base_link" doc="z-up robot frame: cloud positions, fused position"/>
  <arg name="fusion_params" default="$(find reliability_fusion)/config/fusion.yaml"/>
  <arg name="bond" default="--no-bond"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>

  <group ns="camera">
    <node pkg="nodelet" type="nodelet" name="scorer" output="screen"
          args="load reliability_fusion/CameraScorerNodelet /$(arg manager) $(arg bond)">
      <remap from="image" to="$(arg image)"/>
      <remap from="camera_info" to="$(arg camera_info)"/>
      <remap from="target" to="/cloud/target"/>
    </node>
  </group>
  <group ns="cloud">
    <node pkg="nodelet" type="nodelet" name="scorer" output="screen"
          args="load reliability_fusion/CloudScorerNodelet /$(arg manager) $(arg bond)">
      <remap from="points" to="$(arg points)"/>
      <param name="base_frame" value="$(arg base_frame)"/>
    </node>
  </group>
  <node pkg="nodelet" type="nodelet" name="fusion" output="screen"
        args="load reliability_fusion/FusionNodelet /$(arg manager) $(arg bond)">
    <rosparam command="load" file="$(arg fusion_params)"/>
    <param name="output_frame" value="$(arg base_frame)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="markers" output="screen"
        args="load reliability_fusion/ReliabilityMarkersNodelet /$(arg manager) $(arg bond)"/>
</launch>
