<!-- The fusion nodelet: in a manager of its own (a pipeline_manager, respawned whole after a crash),
     or loaded into an existing nodelet manager with manager:=NAME. Example:
       roslaunch reliability_fusion fusion.launch camera_score:=/my_camera/score
-->
<launch>
  <arg name="manager" default="" doc="existing nodelet manager to load into; empty: a manager of its own"/>
  <arg name="name" default="fusion" doc="name of the fusion nodelet"/>
  <arg name="params" default="$(find reliability_fusion)/config/fusion.yaml" doc="parameter file"/>
  <arg name="camera_score" default="camera/score" doc="ModalityScore input of the 'camera' modality"/>
  <arg name="cloud_score" default="cloud/score" doc="ModalityScore input of the 'cloud' modality"/>
  <arg name="fused" default="fused" doc="FusedScore output"/>
  <arg name="use_sim_time" default="false" doc="true when replaying a bag with rosbag play --clock"/>
  <arg name="respawn" default="true" doc="own manager: restart it after a crash"/>
  <arg name="bond" default="false" doc="manager:=NAME: unload the nodelet when its loader dies (see docs/fusion.md)"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <rosparam ns="$(arg name)" command="load" file="$(arg params)"/>

  <node if="$(eval arg('manager') == '')" pkg="reliability_fusion" type="pipeline_manager" name="fusion_manager"
        output="screen" respawn="$(arg respawn)" respawn_delay="1">
    <rosparam param="nodelets" subst_value="true">
      - {name: $(arg name), type: reliability_fusion/FusionNodelet,
         remap: {camera/score: $(arg camera_score), cloud/score: $(arg cloud_score), fused: $(arg fused)}}
    </rosparam>
  </node>

  <node unless="$(eval arg('manager') == '')" pkg="nodelet" type="nodelet" name="$(arg name)" output="screen"
        args="load reliability_fusion/FusionNodelet $(arg manager) $(eval '' if arg('bond') else '--no-bond')">
    <remap from="camera/score" to="$(arg camera_score)"/>
    <remap from="cloud/score" to="$(arg cloud_score)"/>
    <remap from="fused" to="$(arg fused)"/>
  </node>
</launch>
