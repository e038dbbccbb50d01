<?xml version="1.0" encoding="UTF-8"?>
<site>
   <feature id="org.robolanes.feature" version="0.0.0">
      <category name="robolanes"/>
   </feature>
   <category-def name="robolanes" label="RoboLanes">
      <description>Parallel action sequences for robots: languages, analysis and code generation.</description>
   </category-def>
</site>
