<!-- The whole pipeline: the camera scorer, the point-cloud scorer (cloud:=false leaves it out), a
     2-D laser scorer (a non-empty `scan` adds it) and the reliability markers in one nodelet manager
     (zero copy between them and any driver nodelet loaded into it), the fusion in a manager of its
     own, so that a crash of a scorer never takes the fused output down. Each manager is a
     pipeline_manager: it loads its own nodelets, and respawn="true" brings it back whole after a
     crash (the fusion meanwhile reports blind, never CLEAR). The fusion fuses the modalities that
     run. Example, a robot with a camera, a LiDAR and a 2-D safety laser:
       roslaunch reliability_fusion pipeline.launch points:=/velodyne_points scan:=/front_scan -->
<launch>
  <arg name="image" default="/camera/image_raw" doc="sensor_msgs/Image of the camera"/>
  <arg name="camera_info" default="/camera/camera_info" doc="its sensor_msgs/CameraInfo"/>
  <arg name="points" default="/lidar/points" doc="sensor_msgs/PointCloud2 of the LiDAR or depth camera"/>
  <arg name="camera" default="true" doc="false: no camera scorer"/>
  <arg name="cloud" default="true" doc="false (or an empty points): no point-cloud scorer (a robot without a 3-D sensor)"/>
  <arg name="scan" default="" doc="sensor_msgs/LaserScan of a 2-D laser; empty: no laser scorer"/>
  <arg name="base_frame" default="base_link" doc="z-up robot frame: cloud and laser positions, fused position"/>
  <arg name="tf" default="true" doc="false (a bag without /tf): cloud and laser positions stay in their sensor's frame"/>
  <arg name="output_frame" default="$(arg base_frame)" doc="frame of the fused position"/>
  <arg name="scorer_frame" value="$(eval arg('base_frame') if arg('tf') else '')"/>
  <arg name="fusion_params" default="$(find reliability_fusion)/config/fusion.yaml"/>
  <arg name="laser_params" default="$(find reliability_fusion)/config/laser_scorer.yaml" doc="LaserScorerNodelet parameters"/>
  <arg name="manager" default="reliability_manager" doc="the scorers' manager (drivers may load into it)"/>
  <arg name="fusion_manager" default="fusion_manager" doc="the fusion's own manager"/>
  <arg name="respawn" default="true" doc="restart a manager (and its nodelets) that died"/>
  <arg name="use_sim_time" default="false" doc="true when replaying a bag with rosbag play --clock"/>
  <arg name="timeout" default="" doc="the fusion's (and the markers') staleness timeout in s (empty: fusion_params' value)"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <arg name="use_camera" value="$(eval arg('camera') and arg('image') != '')"/>
  <arg name="use_cloud" value="$(eval arg('cloud') and arg('points') != '')"/>
  <arg name="use_laser" value="$(eval arg('scan') != '')"/>
  <!-- the camera associates its detections with the cloud's target, else the laser's -->
  <arg name="camera_target" default="$(eval '/cloud/target' if arg('use_cloud') or not arg('use_laser') else '/laser/target')"
       doc="geometry_msgs/PointStamped the camera scorer associates its detections with"/>

  <node pkg="reliability_fusion" type="pipeline_manager" name="$(arg manager)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam param="nodelets" subst_value="true">
      - {name: /camera/scorer, type: reliability_fusion/CameraScorerNodelet, enabled: $(arg use_camera),
         remap: {image: '$(arg image)', camera_info: '$(arg camera_info)', target: '$(arg camera_target)'}}
      - {name: /cloud/scorer, type: reliability_fusion/CloudScorerNodelet, enabled: $(arg use_cloud),
         remap: {points: '$(arg points)'}}
      - {name: /laser/scorer, type: reliability_fusion/LaserScorerNodelet, enabled: $(arg use_laser),
         remap: {scan: '$(arg scan)'}}
      - {name: /markers, type: reliability_fusion/ReliabilityMarkersNodelet}
    </rosparam>
  </node>
  <param name="/cloud/scorer/base_frame" value="$(arg scorer_frame)"/>
  <group if="$(arg use_laser)">
    <rosparam ns="/laser/scorer" command="load" file="$(arg laser_params)"/>
    <param name="/laser/scorer/base_frame" value="$(arg scorer_frame)"/>
  </group>

  <node pkg="reliability_fusion" type="pipeline_manager" name="$(arg fusion_manager)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam param="nodelets">
      - {name: /fusion, type: reliability_fusion/FusionNodelet}
    </rosparam>
  </node>
  <rosparam ns="fusion" command="load" file="$(arg fusion_params)"/>
  <!-- the modalities that run (the fusion reads the list from a string too) -->
  <param name="/fusion/modalities" value="$(eval ','.join([m for m, on in (('camera', arg('use_camera')),
         ('cloud', arg('use_cloud')), ('laser', arg('use_laser'))) if on]))"/>
  <param name="/fusion/output_frame" value="$(arg output_frame)"/>
  <group if="$(eval arg('timeout') != '')">
    <param name="/fusion/timeout" type="double" value="$(arg timeout)"/>
    <param name="/markers/timeout" type="double" value="$(arg timeout)"/>
  </group>
</launch>
