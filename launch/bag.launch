<!-- A bag of one's own through the pipeline, on the bag's clock (scripts/view-bag picks the topics
     and the frames and calls this). Example:
       roslaunch reliability_fusion bag.launch bag:=/data/my.bag image:=/cam/image_raw camera_info:=/cam/camera_info points:=/velodyne_points
-->
<launch>
  <arg name="bag" doc="the bag to play"/>
  <arg name="image" default="" doc="sensor_msgs/Image topic (empty: no camera scorer)"/>
  <arg name="camera_info" default="" doc="its sensor_msgs/CameraInfo"/>
  <arg name="points" default="" doc="sensor_msgs/PointCloud2 topic (empty: no cloud scorer)"/>
  <arg name="scan" default="" doc="sensor_msgs/LaserScan topic (empty: no laser scorer)"/>
  <arg name="base_frame" default="base_link" doc="the robot's z-up frame (with tf)"/>
  <arg name="tf" default="true" doc="false: the bag has no /tf; positions stay in the sensors' frames"/>
  <arg name="output_frame" default="$(arg base_frame)" doc="frame of the fused position (rviz's fixed frame)"/>
  <arg name="rate" default="1.0" doc="rosbag play rate"/>
  <arg name="start" default="0" doc="s into the bag"/>
  <arg name="duration" default="" doc="s to play (empty: to the end)"/>
  <arg name="delay" default="3" doc="s before the bag starts (the nodelets load)"/>
  <arg name="timeout" default="" doc="the fusion's staleness timeout in s (empty: config/fusion.yaml's); a bag recorded
       with a latency (stamps older than the record time) needs the latency on top"/>
  <arg name="static_tf" default="" doc="'x y z qx qy qz qw parent child': one static transform to publish
       (scripts/view-bag: a floor frame for a bag without tf)"/>
  <arg name="record" default="" doc="write every FusedScore to this CSV"/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(find reliability_fusion)/rviz/fusion.rviz"/>

  <include file="$(find reliability_fusion)/launch/pipeline.launch">
    <arg name="use_sim_time" value="true"/>
    <arg name="image" value="$(eval arg('image') if arg('image') else '/no_camera')"/>
    <arg name="camera" value="$(eval arg('image') != '')"/>
    <arg name="camera_info" value="$(eval arg('camera_info') if arg('camera_info') else '/no_camera_info')"/>
    <arg name="points" value="$(eval arg('points') if arg('points') else '/no_points')"/>
    <arg name="cloud" value="$(eval arg('points') != '')"/>
    <arg name="scan" value="$(arg scan)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="tf" value="$(arg tf)"/>
    <arg name="output_frame" value="$(arg output_frame)"/>
    <arg name="timeout" value="$(arg timeout)"/>
  </include>
  <node if="$(eval arg('static_tf') != '')" pkg="tf2_ros" type="static_transform_publisher" name="ground_frame"
        args="$(arg static_tf)"/>
  <node pkg="rosbag" type="play" name="play" required="true"
        args="$(eval '--clock -q -d %s -r %s -s %s %s %s' % (arg('delay'), arg('rate'), arg('start'), ('-u %s' % arg('duration')) if arg('duration') else '', arg('bag')))"/>
  <node if="$(eval arg('record') != '')" pkg="reliability_fusion" type="record_fused.py" name="record"
        args="$(arg record)" output="screen"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
