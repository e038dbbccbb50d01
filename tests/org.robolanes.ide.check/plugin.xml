<?xml version="1.0" encoding="UTF-8"?>
<?eclipse version="3.4"?>
<plugin>
   <!-- eclipse -application org.robolanes.ide.check.bundlestates -report FILE -->
   <extension id="bundlestates" point="org.eclipse.core.runtime.applications">
      <application cardinality="singleton-global" thread="any" visible="true">
         <run class="org.robolanes.ide.check.BundleStatesApplication"/>
      </application>
   </extension>
</plugin>
