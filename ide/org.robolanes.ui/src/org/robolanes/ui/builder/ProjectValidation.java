package org.robolanes.ui.builder;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.eclipse.core.resources.IContainer;
import org.eclipse.core.resources.IFile;
import org.eclipse.core.resources.IResource;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.core.runtime.IProgressMonitor;
import org.eclipse.core.runtime.SubMonitor;
import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.common.util.WrappedException;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.resource.IResourceServiceProvider;
import org.eclipse.xtext.resource.XtextResourceSet;
import org.eclipse.xtext.util.CancelIndicator;
import org.eclipse.xtext.validation.CheckMode;
import org.eclipse.xtext.validation.Issue;
import org.robolanes.ui.languages.RoboLanesLanguages;

/**
 * Validates every RoboLanes file of a container as {@code robolanes validate} does: all files loaded
 * from disk into one resource set, each validated by its language with every check, and the issues
 * become problem markers. Checking them all together is what makes a change to a robot class show up
 * in the sequences that use it.
 */
public final class ProjectValidation {

	/** Folders never validated: build output and what version control keeps. */
	private static final Set<String> SKIPPED_FOLDERS = Set.of("target", "bin", "node_modules");

	private ProjectValidation() {
	}

	public static void validate(IContainer container, IProgressMonitor monitor) throws CoreException {
		List<IFile> files = new ArrayList<>();
		collect(container, files);
		SubMonitor progress = SubMonitor.convert(monitor, "Validating RoboLanes files", files.size() * 2);
		XtextResourceSet resourceSet = RoboLanesLanguages.injector(RoboLanesLanguages.LANES).getInstance(XtextResourceSet.class);
		Map<IFile, Resource> resources = new LinkedHashMap<>();
		for (IFile file : files) {
			progress.subTask(file.getFullPath().toString());
			URI uri = URI.createFileURI(file.getLocation().toOSString());
			try {
				resources.put(file, resourceSet.getResource(uri, true));
			} catch (WrappedException unreadable) {
				Throwable cause = unreadable.getCause() == null ? unreadable : unreadable.getCause();
				ProblemMarkers.replace(file, List.of(), "cannot be read (" + cause.getMessage() + ").");
			}
			progress.worked(1);
		}
		for (Map.Entry<IFile, Resource> entry : resources.entrySet()) {
			progress.checkCanceled();
			Resource resource = entry.getValue();
			IResourceServiceProvider language = IResourceServiceProvider.Registry.INSTANCE.getResourceServiceProvider(resource.getURI());
			List<Issue> issues = language.getResourceValidator().validate(resource, CheckMode.ALL, CancelIndicator.NullImpl);
			ProblemMarkers.replace(entry.getKey(), issues, null);
			progress.worked(1);
		}
	}

	private static void collect(IContainer container, List<IFile> files) throws CoreException {
		for (IResource member : container.members()) {
			if (member instanceof IContainer folder) {
				if (!SKIPPED_FOLDERS.contains(folder.getName()) && !folder.getName().startsWith(".") && !folder.isDerived()) {
					collect(folder, files);
				}
			} else if (RoboLanesLanguages.isRoboLanesFile(member) && member.getLocation() != null) {
				files.add((IFile) member);
			}
		}
	}
}
