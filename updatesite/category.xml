<?xml version="1.0" encoding="UTF-8"?>
<site>
   <feature id="org.robolanes.feature" version="0.0.0">
      <category name="robolanes"/>
   </feature>
   <feature id="org.robolanes.design.feature" version="0.0.0">
      <category name="robolanes"/>
   </feature>
   <category-def name="robolanes" label="RoboLanes">
      <description>Parallel action sequences for robots: languages, analysis, code generation and a Sirius lane diagram.</description>
   </category-def>
   <!-- Where p2 finds what the Sirius viewpoint needs beyond this repository: Sirius, and the Eclipse release
        with GMF, EMF Transaction and Xtext's UI that Sirius builds on. Only metadata here: the build never
        reads these repositories. -->
   <repository-reference location="https://download.eclipse.org/sirius/updates/releases/7.6.0/2025-09" enabled="true"/>
   <repository-reference location="https://download.eclipse.org/releases/2026-03" enabled="true"/>
</site>
