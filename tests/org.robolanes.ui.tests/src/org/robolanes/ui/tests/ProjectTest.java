package org.robolanes.ui.tests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.robolanes.ui.tests.Workbench.controls;
import static org.robolanes.ui.tests.Workbench.page;
import static org.robolanes.ui.tests.Workbench.press;
import static org.robolanes.ui.tests.Workbench.titled;
import static org.robolanes.ui.tests.Workbench.waitForBuild;
import static org.robolanes.ui.tests.Workbench.whenShellOpens;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;

import org.eclipse.core.resources.IFile;
import org.eclipse.core.resources.IFolder;
import org.eclipse.core.resources.IMarker;
import org.eclipse.core.resources.IProject;
import org.eclipse.core.resources.IResource;
import org.eclipse.core.resources.ResourcesPlugin;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.jface.text.IDocument;
import org.eclipse.swt.SWT;
import org.eclipse.swt.widgets.Combo;
import org.eclipse.swt.widgets.Event;
import org.eclipse.ui.IPageLayout;
import org.eclipse.ui.PlatformUI;
import org.eclipse.ui.handlers.IHandlerService;
import org.eclipse.ui.ide.IDE;
import org.eclipse.ui.texteditor.ITextEditor;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robolanes.ui.builder.AddNatureHandler;
import org.robolanes.ui.builder.ProblemMarkers;
import org.robolanes.ui.builder.RoboLanesNature;
import org.robolanes.ui.picture.LanePictureView;

/** The example project: validation on save, across files, and the commands on a sequence. */
class ProjectTest {

	private IProject project;
	private IFile sequence;
	private IFile robotClass;
	private String sequenceText;
	private String robotClassText;

	@BeforeEach
	void project() throws Exception {
		project = ExampleProject.vacuum();
		sequence = project.getFile("empty-bin.lanes");
		robotClass = project.getFile("vacuum.robotclass");
		sequenceText = sequence.readString();
		robotClassText = robotClass.readString();
	}

	@AfterEach
	void restore() throws CoreException {
		page().closeAllEditors(false);
		write(sequence, sequenceText);
		write(robotClass, robotClassText);
		waitForBuild();
	}

	@Test
	void theWizardMadeARoboLanesProjectFromTheExample() throws CoreException {
		assertTrue(project.hasNature(RoboLanesNature.ID));
		assertTrue(sequence.exists() && robotClass.exists());
		assertEquals(List.of(), markers(sequence), "the example has no problems");
	}

	@Test
	void anErrorSavedInTheEditorBecomesAMarkerWithItsIssueCode() throws Exception {
		ITextEditor editor = (ITextEditor) IDE.openEditor(page(), sequence);
		IDocument document = editor.getDocumentProvider().getDocument(editor.getEditorInput());
		document.set(document.get().replace("CleaningDevice.Discharge()", "CleaningDevice.Dischrge()"));
		editor.doSave(null);
		waitForBuild();
		List<IMarker> markers = markers(sequence);
		assertEquals(1, markers.size(), "markers: " + describe(markers));
		IMarker marker = markers.get(0);
		assertEquals("Unknown action 'CleaningDevice.Dischrge'. Did you mean 'CleaningDevice.Discharge'?", marker.getAttribute(IMarker.MESSAGE));
		assertEquals("unknown-reference", marker.getAttribute(ProblemMarkers.CODE));
		assertEquals(5, marker.getAttribute(IMarker.LINE_NUMBER, -1));
		assertEquals(IMarker.SEVERITY_ERROR, marker.getAttribute(IMarker.SEVERITY, -1));
		page().showView(IPageLayout.ID_PROBLEM_VIEW);
		Workbench.screenshot("workbench-with-error-marker");
	}

	@Test
	void changingTheRobotClassRevalidatesItsSequences() throws Exception {
		write(robotClass, robotClassText.replace("action Stop()", "action Halt()"));
		waitForBuild();
		List<IMarker> markers = markers(sequence);
		assertEquals(1, markers.size(), "markers: " + describe(markers));
		assertEquals("unknown-reference", markers.get(0).getAttribute(ProblemMarkers.CODE));
		write(robotClass, robotClassText);
		waitForBuild();
		assertEquals(List.of(), markers(sequence), "fixing the robot class clears the sequence's marker");
	}

	@Test
	void anImportedProjectIsValidatedOnceItHasTheNature() throws Exception {
		IProject imported = ResourcesPlugin.getWorkspace().getRoot().getProject("imported");
		imported.create(null);
		imported.open(null);
		try {
			IFile copy = imported.getFile("empty-bin.lanes");
			copy.create(new ByteArrayInputStream(sequenceText.replace("DriveBase.Stop()", "DriveBase.Stp()").getBytes(StandardCharsets.UTF_8)), false, null);
			imported.getFile("vacuum.robotclass").create(new ByteArrayInputStream(robotClassText.getBytes(StandardCharsets.UTF_8)), false, null);
			waitForBuild();
			assertEquals(List.of(), markers(copy), "no nature, no validation");
			AddNatureHandler.addNature(imported);
			waitForBuild();
			assertEquals(List.of("Unknown action 'DriveBase.Stp'. Did you mean 'DriveBase.Stop'?"),
					markers(copy).stream().map(marker -> marker.getAttribute(IMarker.MESSAGE, "?")).toList());
		} finally {
			imported.delete(true, null);
		}
	}

	@Test
	void generateCodeWritesTheTargetsFilesIntoTheProject() throws Exception {
		IDE.openEditor(page(), sequence);
		whenShellOpens(titled("Generate code").and(shell -> !controls(shell, Combo.class).isEmpty()), dialog -> {
			Combo targets = controls(dialog, Combo.class).get(0);
			int python = Arrays.asList(targets.getItems()).indexOf(Arrays.stream(targets.getItems())
					.filter(item -> item.startsWith("python ")).findFirst().orElseThrow());
			targets.select(python);
			targets.notifyListeners(SWT.Modify, new Event());
			whenShellOpens(titled("Generate code").and(shell -> controls(shell, Combo.class).isEmpty()), done -> press(done, "OK"));
			press(dialog, "Generate");
		});
		execute("org.robolanes.ui.generateCode");
		IFolder output = project.getFolder("generated/empty-bin-python");
		assertTrue(output.exists(), "the output folder is in the workspace (refreshed)");
		List<IResource> files = Arrays.asList(output.members());
		assertTrue(files.stream().anyMatch(file -> "py".equals(file.getFileExtension())), "generated: " + files);
	}

	@Test
	void openLanePictureShowsTheSequencesSvg() throws Exception {
		IDE.openEditor(page(), sequence);
		execute("org.robolanes.ui.openLanePicture");
		LanePictureView view = (LanePictureView) page().findView(LanePictureView.ID);
		assertNotNull(view, "the Lane Picture view is open");
		assertTrue(view.svg().startsWith("<svg") || view.svg().contains("<svg"), "an SVG picture");
		assertTrue(view.svg().contains("discharge"), "with the sequence's actions");
		assertNotNull(view.image(), "drawn by SWT");
		assertTrue(view.image().getBounds().width > 100, "of real size: " + view.image().getBounds());
	}

	private static void execute(String command) throws Exception {
		PlatformUI.getWorkbench().getService(IHandlerService.class).executeCommand(command, null);
	}

	private static void write(IFile file, String text) throws CoreException {
		file.setContents(new ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8)), IResource.FORCE, null);
	}

	private static List<IMarker> markers(IFile file) throws CoreException {
		return Arrays.asList(file.findMarkers(ProblemMarkers.TYPE, false, IResource.DEPTH_ZERO));
	}

	private static String describe(List<IMarker> markers) {
		return markers.stream().map(marker -> marker.getAttribute(IMarker.MESSAGE, "?")).toList().toString();
	}
}
