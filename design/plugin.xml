<?xml version="1.0" encoding="UTF-8"?>
<?eclipse version="3.4"?>
<plugin>
   <!-- Sirius loads this class to make the plug-in start; its start() registers description/robolanes.odesign. -->
   <extension point="org.eclipse.sirius.componentization">
      <component
            class="org.robolanes.design.RoboLanesDesignPlugin"
            id="org.robolanes.design"
            name="RoboLanes">
      </component>
   </extension>
   <!-- Lets EMF, and so Sirius, open the two languages' files in Eclipse: the languages have no UI
        bundle yet that would register them (see RoboLanesResourceFactory). -->
   <extension point="org.eclipse.emf.ecore.extension_parser">
      <parser type="lanes" class="org.robolanes.design.resources.RoboLanesResourceFactory"/>
      <parser type="robotclass" class="org.robolanes.design.resources.RoboLanesResourceFactory"/>
   </extension>
</plugin>
