<!-- The demo: the pipeline on the demo bag (scripts/demo builds it) with rosbag play -clock;
     rviz:=true opens rviz with rviz/fusion.rviz. -->
<launch>
  <arg name="bag" doc="the demo bag (make_demo_bag)"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default="" doc="write every FusedScore to this CSV"/>
  <include file="$(find reliability_fusion)/launch/pipeline.launch">
    <arg name="use_sim_time" value="true"/>
  </include>
  <node pkg="rosbag" type="play" name="play" args="--clock -q -d 3 $(arg bag)" required="true"/>
  <node if="$(eval arg('record') != '')" pkg="reliability_fusion" type="record_fused.py" name="record"
        args="$(arg record)" output="screen"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find reliability_fusion)/rviz/fusion.rviz"/>
</launch>
