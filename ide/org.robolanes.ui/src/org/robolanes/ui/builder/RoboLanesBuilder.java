package org.robolanes.ui.builder;

import java.util.Map;

import org.eclipse.core.resources.IProject;
import org.eclipse.core.resources.IResourceDelta;
import org.eclipse.core.resources.IncrementalProjectBuilder;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.core.runtime.IProgressMonitor;
import org.robolanes.ui.languages.RoboLanesLanguages;

/**
 * Revalidates all RoboLanes files of the project whenever one of them changed (saved, added,
 * deleted): a robot class is used by every sequence of its folder, and projects are small.
 */
public class RoboLanesBuilder extends IncrementalProjectBuilder {

	public static final String ID = "org.robolanes.ui.builder";

	@Override
	protected IProject[] build(int kind, Map<String, String> arguments, IProgressMonitor monitor) throws CoreException {
		IResourceDelta delta = kind == FULL_BUILD ? null : getDelta(getProject());
		if (delta == null || touchesRoboLanesFiles(delta)) {
			ProjectValidation.validate(getProject(), monitor);
		}
		return null;
	}

	private static boolean touchesRoboLanesFiles(IResourceDelta delta) throws CoreException {
		boolean[] touched = { false };
		delta.accept(child -> {
			touched[0] |= RoboLanesLanguages.isRoboLanesFile(child.getResource());
			return !touched[0];
		});
		return touched[0];
	}

	@Override
	protected void clean(IProgressMonitor monitor) throws CoreException {
		ProblemMarkers.clear(getProject());
	}
}
