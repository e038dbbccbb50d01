package org.robolanes.ui.wizard;

import java.io.IOException;
import java.io.InputStream;
import java.net.URL;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Enumeration;
import java.util.List;

import org.eclipse.core.resources.IFile;
import org.eclipse.core.resources.IProject;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.core.runtime.IProgressMonitor;
import org.osgi.framework.Bundle;
import org.osgi.framework.FrameworkUtil;

/** The examples shipped in this bundle (under {@code examples/}, copied there by the build), for new projects. */
public final class ExampleProjects {

	private static final String ROOT = "examples/";

	private ExampleProjects() {
	}

	/** The example names (folder names), sorted. */
	public static List<String> names() {
		List<String> names = new ArrayList<>();
		Enumeration<String> entries = bundle().getEntryPaths(ROOT);
		while (entries != null && entries.hasMoreElements()) {
			String entry = entries.nextElement();
			if (entry.endsWith("/")) {
				names.add(entry.substring(ROOT.length(), entry.length() - 1));
			}
		}
		Collections.sort(names);
		return names;
	}

	/** Copies the example's files into the project's root folder. */
	public static void copy(String example, IProject project, IProgressMonitor monitor) throws CoreException, IOException {
		Enumeration<URL> files = bundle().findEntries(ROOT + example, "*", false);
		while (files != null && files.hasMoreElements()) {
			URL url = files.nextElement();
			if (url.getPath().endsWith("/")) {
				continue;
			}
			String name = url.getPath().substring(url.getPath().lastIndexOf('/') + 1);
			IFile file = project.getFile(name);
			try (InputStream content = url.openStream()) {
				file.create(content, false, monitor);
			}
		}
	}

	private static Bundle bundle() {
		return FrameworkUtil.getBundle(ExampleProjects.class);
	}
}
