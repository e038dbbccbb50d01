package org.robolanes.ui.languages;

import java.util.Set;

import org.eclipse.core.resources.IResource;
import org.robolanes.lanes.ide.LanesIdeSetup;
import org.robolanes.robotclass.ide.RobotClassIdeSetup;

import com.google.inject.Injector;

/**
 * The two RoboLanes languages with their IDE services (the same ones the language server uses),
 * set up once per workbench. The robot-class language goes first, so that the sequence language's
 * setup keeps it instead of registering a plain one.
 */
public final class RoboLanesLanguages {

	public static final String ROBOT_CLASS = "robotclass";
	public static final String LANES = "lanes";
	public static final Set<String> EXTENSIONS = Set.of(ROBOT_CLASS, LANES);

	private static Injector robotClass;
	private static Injector lanes;

	private RoboLanesLanguages() {
	}

	/** The injector of the language of files with this extension. */
	public static synchronized Injector injector(String fileExtension) {
		if (robotClass == null) {
			robotClass = new RobotClassIdeSetup().createInjectorAndDoEMFRegistration();
			lanes = new LanesIdeSetup().createInjectorAndDoEMFRegistration();
		}
		if (LANES.equals(fileExtension)) {
			return lanes;
		}
		if (ROBOT_CLASS.equals(fileExtension)) {
			return robotClass;
		}
		throw new IllegalArgumentException("Not a RoboLanes file extension: " + fileExtension);
	}

	public static boolean isRoboLanesFile(IResource resource) {
		return resource.getType() == IResource.FILE && EXTENSIONS.contains(resource.getFileExtension());
	}
}
