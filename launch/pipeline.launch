<!-- The whole pipeline in one nodelet manager: camera scorer, point-cloud scorer, optionally a
     2-D laser scorer, fusion and the reliability markers. For a robot or a bag: remap the inputs
     with the args. cloud:=false leaves the point-cloud scorer out, a non-empty `scan` adds the
     laser scorer (group ns `laser`); the fusion fuses the modalities that run. Example, a robot
     with a camera, a LiDAR and a 2-D safety laser:
       roslaunch reliability_fusion pipeline.launch points:=/velodyne_points scan:=/front_scan -->
<launch>
  <arg name="manager" default="reliability_manager"/>
  <arg name="image" default="/camera/image_raw" doc="sensor_msgs/Image of the camera"/>
  <arg name="camera_info" default="/camera/camera_info" doc="its sensor_msgs/CameraInfo"/>
  <arg name="points" default="/lidar/points" doc="sensor_msgs/PointCloud2 of the LiDAR or depth camera"/>
  <arg name="cloud" default="true" doc="false (or an empty points): no point-cloud scorer (a robot without a 3-D sensor)"/>
  <arg name="scan" default="" doc="sensor_msgs/LaserScan of a 2-D laser; empty: no laser scorer"/>
  <arg name="base_frame" default="base_link" doc="z-up robot frame: cloud and laser positions, fused position"/>
  <arg name="fusion_params" default="$(find reliability_fusion)/config/fusion.yaml"/>
  <arg name="laser_params" default="$(find reliability_fusion)/config/laser_scorer.yaml" doc="LaserScorerNodelet parameters"/>
  <arg name="bond" default="--no-bond"/>
  <arg name="use_cloud" value="$(eval arg('cloud') and arg('points') != '')"/>
  <arg name="use_laser" value="$(eval arg('scan') != '')"/>
  <!-- the camera associates its detections with the cloud's target, else the laser's -->
  <arg name="camera_target" default="$(eval '/cloud/target' if arg('use_cloud') or not arg('use_laser') else '/laser/target')"
       doc="geometry_msgs/PointStamped the camera scorer associates its detections with"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>

  <group ns="camera">
    <node pkg="nodelet" type="nodelet" name="scorer" output="screen"
          args="load reliability_fusion/CameraScorerNodelet /$(arg manager) $(arg bond)">
      <remap from="image" to="$(arg image)"/>
      <remap from="camera_info" to="$(arg camera_info)"/>
      <remap from="target" to="$(arg camera_target)"/>
    </node>
  </group>
  <group ns="cloud" if="$(arg use_cloud)">
    <node pkg="nodelet" type="nodelet" name="scorer" output="screen"
          args="load reliability_fusion/CloudScorerNodelet /$(arg manager) $(arg bond)">
      <remap from="points" to="$(arg points)"/>
      <param name="base_frame" value="$(arg base_frame)"/>
    </node>
  </group>
  <group ns="laser" if="$(arg use_laser)">
    <node pkg="nodelet" type="nodelet" name="scorer" output="screen"
          args="load reliability_fusion/LaserScorerNodelet /$(arg manager) $(arg bond)">
      <rosparam command="load" file="$(arg laser_params)"/>
      <remap from="scan" to="$(arg scan)"/>
      <param name="base_frame" value="$(arg base_frame)"/>
    </node>
  </group>
  <node pkg="nodelet" type="nodelet" name="fusion" output="screen"
        args="load reliability_fusion/FusionNodelet /$(arg manager) $(arg bond)">
    <rosparam command="load" file="$(arg fusion_params)"/>
    <rosparam param="modalities" if="$(eval arg('use_cloud') and arg('use_laser'))">[camera, cloud, laser]</rosparam>
    <rosparam param="modalities" if="$(eval not arg('use_cloud') and arg('use_laser'))">[camera, laser]</rosparam>
    <rosparam param="modalities" if="$(eval not arg('use_cloud') and not arg('use_laser'))">[camera]</rosparam>
    <param name="output_frame" value="$(arg base_frame)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="markers" output="screen"
        args="load reliability_fusion/ReliabilityMarkersNodelet /$(arg manager) $(arg bond)"/>
</launch>
