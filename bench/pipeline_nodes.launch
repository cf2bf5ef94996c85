<!-- The pipeline of launch/pipeline.launch with every part a process of its own (camera_scorer_node,
     cloud_scorer_node, laser_scorer_node, fusion_node, the markers as a standalone nodelet): the
     same topics and parameters, for scripts/bench-pipeline's comparison with the shared manager. -->
<launch>
  <arg name="image" default="/camera/image_raw"/>
  <arg name="camera_info" default="/camera/camera_info"/>
  <arg name="points" default="/lidar/points"/>
  <arg name="scan" default=""/>
  <arg name="base_frame" default="base_link"/>
  <arg name="fusion_params" default="$(find reliability_fusion)/config/fusion.yaml"/>
  <arg name="laser_params" default="$(find reliability_fusion)/config/laser_scorer.yaml"/>
  <arg name="use_laser" value="$(eval arg('scan') != '')"/>

  <node pkg="reliability_fusion" type="camera_scorer_node" name="scorer" ns="camera" output="screen">
    <remap from="image" to="$(arg image)"/>
    <remap from="camera_info" to="$(arg camera_info)"/>
    <remap from="target" to="/cloud/target"/>
  </node>
  <node pkg="reliability_fusion" type="cloud_scorer_node" name="scorer" ns="cloud" output="screen">
    <remap from="points" to="$(arg points)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
  </node>
  <node if="$(arg use_laser)" pkg="reliability_fusion" type="laser_scorer_node" name="scorer" ns="laser" output="screen">
    <remap from="scan" to="$(arg scan)"/>
    <rosparam command="load" file="$(arg laser_params)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="markers" args="standalone reliability_fusion/ReliabilityMarkersNodelet"
        output="screen"/>
  <node pkg="reliability_fusion" type="fusion_node" name="fusion" output="screen">
    <rosparam command="load" file="$(arg fusion_params)"/>
    <rosparam param="modalities" if="$(arg use_laser)">[camera, cloud, laser]</rosparam>
    <param name="output_frame" value="$(arg base_frame)"/>
  </node>
</launch>
