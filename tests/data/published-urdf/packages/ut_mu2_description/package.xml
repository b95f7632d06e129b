<?xml version="1.0"?>
<package format="2">
  <name>ut_mu2_description</name>
  <version>0.0.0</version>
  <description>pedilab test data</description>
  <maintainer email="none@example.com">none</maintainer>
  <license>MIT</license>
</package>
