<?xml version="1.0" encoding="UTF-8"?>
<?eclipse version="3.4"?>
<plugin>
   <!-- The two file types, opened in the platform's generic editor. -->
   <extension point="org.eclipse.core.contenttype.contentTypes">
      <content-type id="org.robolanes.robotclass" name="RoboLanes Robot Class" base-type="org.eclipse.core.runtime.text"
            file-extensions="robotclass" default-charset="UTF-8" priority="high"/>
      <content-type id="org.robolanes.lanes" name="RoboLanes Sequence" base-type="org.eclipse.core.runtime.text"
            file-extensions="lanes" default-charset="UTF-8" priority="high"/>
   </extension>
   <extension point="org.eclipse.ui.editors">
      <editorContentTypeBinding contentTypeId="org.robolanes.robotclass" editorId="org.eclipse.ui.genericeditor.GenericEditor"/>
      <editorContentTypeBinding contentTypeId="org.robolanes.lanes" editorId="org.eclipse.ui.genericeditor.GenericEditor"/>
   </extension>

   <!-- What the generic editor does with them: all of it from the languages' IDE services. -->
   <extension point="org.eclipse.ui.genericeditor.presentationReconcilers">
      <presentationReconciler class="org.robolanes.ui.editor.RoboLanesPresentationReconciler" contentType="org.robolanes.robotclass"/>
      <presentationReconciler class="org.robolanes.ui.editor.RoboLanesPresentationReconciler" contentType="org.robolanes.lanes"/>
   </extension>
   <extension point="org.eclipse.ui.genericeditor.contentAssistProcessors">
      <contentAssistProcessor class="org.robolanes.ui.editor.RoboLanesContentAssistProcessor" contentType="org.robolanes.robotclass"/>
      <contentAssistProcessor class="org.robolanes.ui.editor.RoboLanesContentAssistProcessor" contentType="org.robolanes.lanes"/>
   </extension>
   <extension point="org.eclipse.ui.genericeditor.hoverProviders">
      <hoverProvider id="org.robolanes.ui.hover.robotclass" class="org.robolanes.ui.editor.RoboLanesTextHover" contentType="org.robolanes.robotclass"/>
      <hoverProvider id="org.robolanes.ui.hover.lanes" class="org.robolanes.ui.editor.RoboLanesTextHover" contentType="org.robolanes.lanes"/>
   </extension>
   <extension point="org.eclipse.core.runtime.adapters">
      <factory adaptableType="org.eclipse.ui.texteditor.ITextEditor" class="org.robolanes.ui.outline.OutlineAdapterFactory">
         <adapter type="org.eclipse.ui.views.contentoutline.IContentOutlinePage"/>
      </factory>
   </extension>

   <!-- Validation on save: a nature, its builder, and the markers it makes. -->
   <extension id="nature" name="RoboLanes" point="org.eclipse.core.resources.natures">
      <runtime><run class="org.robolanes.ui.builder.RoboLanesNature"/></runtime>
      <builder id="org.robolanes.ui.builder"/>
   </extension>
   <extension id="builder" name="RoboLanes Validation" point="org.eclipse.core.resources.builders">
      <builder hasNature="true"><run class="org.robolanes.ui.builder.RoboLanesBuilder"/></builder>
   </extension>
   <extension id="problem" name="RoboLanes Problem" point="org.eclipse.core.resources.markers">
      <super type="org.eclipse.core.resources.problemmarker"/>
      <super type="org.eclipse.core.resources.textmarker"/>
      <persistent value="true"/>
      <attribute name="code"/>
   </extension>

   <!-- Commands on sequences, in a RoboLanes menu and the context menu of .lanes files. -->
   <extension point="org.eclipse.ui.commands">
      <category id="org.robolanes.ui.category" name="RoboLanes"/>
      <command id="org.robolanes.ui.generateCode" categoryId="org.robolanes.ui.category" name="Generate code..."
            description="Generate code for a target from the selected sequence"
            defaultHandler="org.robolanes.ui.commands.GenerateCodeHandler"/>
      <command id="org.robolanes.ui.openLanePicture" categoryId="org.robolanes.ui.category" name="Open lane picture"
            description="Show the lane picture of the selected sequence"
            defaultHandler="org.robolanes.ui.commands.OpenLanePictureHandler"/>
      <command id="org.robolanes.ui.addNature" categoryId="org.robolanes.ui.category" name="Validate RoboLanes files"
            description="Validate the RoboLanes files of the selected project on every save"
            defaultHandler="org.robolanes.ui.builder.AddNatureHandler"/>
   </extension>
   <extension point="org.eclipse.ui.menus">
      <menuContribution locationURI="menu:org.eclipse.ui.main.menu?after=additions">
         <menu id="org.robolanes.ui.menu" label="&amp;RoboLanes">
            <command commandId="org.robolanes.ui.generateCode"/>
            <command commandId="org.robolanes.ui.openLanePicture"/>
         </menu>
      </menuContribution>
      <menuContribution locationURI="popup:org.eclipse.ui.popup.any?after=additions">
         <menu id="org.robolanes.ui.popup" label="RoboLanes">
            <visibleWhen checkEnabled="false">
               <with variable="selection">
                  <count value="1"/>
                  <iterate>
                     <adapt type="org.eclipse.core.resources.IFile">
                        <test property="org.eclipse.core.resources.extension" value="lanes"/>
                     </adapt>
                  </iterate>
               </with>
            </visibleWhen>
            <command commandId="org.robolanes.ui.generateCode"/>
            <command commandId="org.robolanes.ui.openLanePicture"/>
         </menu>
      </menuContribution>
   </extension>
   <!-- Projects not made by the wizard (imported, checked out) get validation from their Configure menu. -->
   <extension point="org.eclipse.ui.menus">
      <menuContribution locationURI="popup:org.eclipse.ui.projectConfigure?after=additions">
         <command commandId="org.robolanes.ui.addNature">
            <visibleWhen checkEnabled="false">
               <with variable="selection">
                  <count value="1"/>
                  <iterate>
                     <adapt type="org.eclipse.core.resources.IProject">
                        <not><test property="org.eclipse.core.resources.projectNature" value="org.robolanes.ui.nature"/></not>
                     </adapt>
                  </iterate>
               </with>
            </visibleWhen>
         </command>
      </menuContribution>
   </extension>
   <extension point="org.eclipse.ui.views">
      <category id="org.robolanes.ui.views" name="RoboLanes"/>
      <view id="org.robolanes.ui.lanePicture" category="org.robolanes.ui.views" name="Lane Picture"
            class="org.robolanes.ui.picture.LanePictureView"/>
   </extension>
   <extension point="org.eclipse.ui.newWizards">
      <category id="org.robolanes.ui.wizards" name="RoboLanes"/>
      <wizard id="org.robolanes.ui.newProject" category="org.robolanes.ui.wizards" name="RoboLanes Project"
            class="org.robolanes.ui.wizard.NewRoboLanesProjectWizard" project="true"
            finalPerspective="org.eclipse.ui.resourcePerspective">
         <description>A project for robot classes and sequences, started from an example.</description>
      </wizard>
   </extension>
</plugin>
