<library path="lib/libreliability_fusion_test_nodelets">
  <class name="reliability_fusion/ZeroCopyProbe" type="reliability_fusion::ZeroCopyProbe"
         base_class_type="nodelet::Nodelet">
    <description>Test only (built with the tests): shows that a scorer in the same manager receives the published object.</description>
  </class>
</library>
