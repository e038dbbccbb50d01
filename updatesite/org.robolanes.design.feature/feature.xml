<?xml version="1.0" encoding="UTF-8"?>
<feature
      id="org.robolanes.design.feature"
      label="RoboLanes Lane Diagram (Sirius)"
      version="0.1.0.qualifier"
      provider-name="RoboLanes">

   <description>
      A Sirius viewpoint for RoboLanes sequences: each resource of the robot class is a lane, actions sit
      on their lane, dependencies ("after") are arrows, and actions in a forbidden overlap, a data race or
      a cycle are drawn in red. Needs Sirius (7.4 or newer) with its AQL interpreter; when the Sirius
      update site is reachable, installing this feature brings them along.
   </description>

   <copyright>
      Copyright (c) 2026 the RoboLanes authors.
   </copyright>

   <license url="https://www.eclipse.org/legal/epl-2.0/">
      Eclipse Public License 2.0 (https://www.eclipse.org/legal/epl-2.0/).
   </license>

   <requires>
      <import feature="org.robolanes.feature" version="0.1.0" match="compatible"/>
   </requires>

   <plugin id="org.robolanes.design" version="0.0.0"/>
</feature>
