<!-- The fusion nodelet: starts its own nodelet manager, or loads into an existing one with
     manager:=NAME. Example:
       roslaunch reliability_fusion fusion.launch camera_score:=/my_camera/score
-->
<launch>
  <arg name="manager" default="" doc="existing nodelet manager to load into; empty: start fusion_manager"/>
  <arg name="name" default="fusion" doc="name of the fusion nodelet"/>
  <arg name="params" default="$(find reliability_fusion)/config/fusion.yaml" doc="parameter file"/>
  <arg name="camera_score" default="camera/score" doc="ModalityScore input of the 'camera' modality"/>
  <arg name="cloud_score" default="cloud/score" doc="ModalityScore input of the 'cloud' modality"/>
  <arg name="fused" default="fused" doc="FusedScore output"/>
  <arg name="use_sim_time" default="false" doc="true when replaying a bag with rosbag play --clock"/>
  <arg name="bond" default="false" doc="unload the nodelet when its loader dies (see README: bond)"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <arg name="bond_arg" value="$(eval '' if arg('bond') else '--no-bond')"/>

  <node if="$(eval arg('manager') == '')" pkg="nodelet" type="nodelet" name="fusion_manager" args="manager"
        output="screen"/>
  <arg name="manager_name" value="$(eval 'fusion_manager' if arg('manager') == '' else arg('manager'))"/>

  <node pkg="nodelet" type="nodelet" name="$(arg name)" output="screen"
        args="load reliability_fusion/FusionNodelet $(arg manager_name) $(arg bond_arg)">
    <rosparam command="load" file="$(arg params)"/>
    <remap from="camera/score" to="$(arg camera_score)"/>
    <remap from="cloud/score" to="$(arg cloud_score)"/>
    <remap from="fused" to="$(arg fused)"/>
  </node>
</launch>
