<?xml version="1.0" encoding="UTF-8"?>
<?eclipse version="3.0"?>
<plugin>
   <extension point="org.eclipse.emf.ecore.generated_package">
      <package
            uri="http://www.robolanes.org/robolanes/1.0"
            class="org.robolanes.RobolanesPackage"
            genModel="model/robolanes.genmodel"/>
   </extension>
   <extension point="org.eclipse.emf.ecore.protocol_parser">
      <parser
            protocolName="robolanes"
            class="org.robolanes.library.PrimitiveTypes$ResourceFactory"/>
   </extension>
</plugin>
