<library path="lib/libreliability_fusion_nodelets">
  <class name="reliability_fusion/FusionNodelet" type="reliability_fusion::FusionNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Reliability-weighted fusion of ModalityScore topics into FusedScore.</description>
  </class>
</library>
