<library path="lib/libreliability_fusion_nodelets">
  <class name="reliability_fusion/FusionNodelet" type="reliability_fusion::FusionNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Reliability-weighted fusion of ModalityScore topics into FusedScore.</description>
  </class>
  <class name="reliability_fusion/CameraScorerNodelet" type="reliability_fusion::CameraScorerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Scores the tracked person in a camera stream: sensor_msgs/Image in, ModalityScore out.</description>
  </class>
  <class name="reliability_fusion/CloudScorerNodelet" type="reliability_fusion::CloudScorerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Scores the tracked person in LiDAR or depth clouds: PointCloud2 in, ModalityScore and target out.</description>
  </class>
  <class name="reliability_fusion/LaserScorerNodelet" type="reliability_fusion::LaserScorerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Scores the tracked person in a 2-D laser's legs: LaserScan in, ModalityScore and target out.</description>
  </class>
  <class name="reliability_fusion/ReliabilityMarkersNodelet" type="reliability_fusion::ReliabilityMarkersNodelet"
         base_class_type="nodelet::Nodelet">
    <description>FusedScore to rviz markers: the person coloured by reliability, a label, one marker per modality.</description>
  </class>
  <class name="reliability_fusion/ScoreSimulatorNodelet" type="reliability_fusion::ScoreSimulatorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The thesis' simulated modality as a ModalityScore stream (pattern, mean/std letters, phase length, seed, rate).</description>
  </class>
</library>
