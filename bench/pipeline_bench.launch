<!-- scripts/bench-pipeline's launch: the pipeline on the simulated clock (rosbag play clock, started
     by the script) as one shared manager (layout:=manager, launch/pipeline.launch as it is), as
     separate nodes (layout:=nodes, bench/pipeline_nodes.launch), or as one shared manager with the
     camera's whole-frame pass in the image callback and OpenCV's own threads (layout:=sync: the
     pipeline before issue 15), and the recorder of every score and FusedScore
     (scripts/bench_recorder.py). -->
<launch>
  <arg name="layout" default="manager" doc="manager or nodes"/>
  <arg name="scan" default="" doc="/scan: with the laser scorer"/>
  <arg name="events" doc="the recorder's event CSV"/>
  <arg name="ready" doc="file the recorder writes once every topic is connected"/>
  <arg name="full_scan_nice" default="" doc="the camera scorer's ~full_scan_nice (empty: its default)"/>
  <arg name="modalities" value="$(eval 'camera,cloud,laser' if arg('scan') else 'camera,cloud')"/>
  <param name="/use_sim_time" value="true"/>
  <param if="$(eval arg('full_scan_nice') != '')" name="/camera/scorer/full_scan_nice" value="$(arg full_scan_nice)" type="int"/>
  <group if="$(eval arg('layout') == 'sync')">
    <param name="/camera/scorer/full_scan_thread" value="false"/>
    <param name="/camera/scorer/opencv_threads" value="0"/>
  </group>
  <include if="$(eval arg('layout') in ('manager', 'sync'))" file="$(find reliability_fusion)/launch/pipeline.launch">
    <arg name="scan" value="$(arg scan)"/>
    <arg name="respawn" value="false"/>
  </include>
  <include if="$(eval arg('layout') == 'nodes')" file="$(dirname)/pipeline_nodes.launch">
    <arg name="scan" value="$(arg scan)"/>
  </include>
  <node pkg="reliability_fusion" type="bench_recorder.py" name="bench_recorder" output="screen"
        args="--events $(arg events) --ready $(arg ready) --modalities $(arg modalities)"/>
</launch>
