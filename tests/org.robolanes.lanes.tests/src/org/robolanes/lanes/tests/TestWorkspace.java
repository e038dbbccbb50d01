package org.robolanes.lanes.tests;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.EObject;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.resource.IResourceServiceProvider;
import org.eclipse.xtext.resource.XtextResourceSet;
import org.eclipse.xtext.util.CancelIndicator;
import org.eclipse.xtext.validation.CheckMode;
import org.eclipse.xtext.validation.Issue;

import com.google.inject.Injector;

/** RoboLanes files in a folder on disk, loaded into one resource set and validated as the command line does. */
final class TestWorkspace {

	private final Path root;
	private final XtextResourceSet resourceSet;

	TestWorkspace(Path root, Injector injector) {
		this.root = root;
		this.resourceSet = injector.getInstance(XtextResourceSet.class);
	}

	/** The shipped examples folder of the repository. */
	static Path examples() {
		return Path.of(System.getProperty("robolanes.root", "../..")).resolve("examples");
	}

	static String read(Path file) {
		try {
			return Files.readString(file);
		} catch (IOException e) {
			throw new UncheckedIOException(e);
		}
	}

	TestWorkspace file(String path, String text) {
		try {
			Path file = root.resolve(path);
			Files.createDirectories(file.getParent());
			Files.writeString(file, text);
			return this;
		} catch (IOException e) {
			throw new UncheckedIOException(e);
		}
	}

	Resource load(String path) {
		return resourceSet.getResource(URI.createFileURI(root.resolve(path).toAbsolutePath().toString()), true);
	}

	/** The root object of a file, e.g. its Sequence. */
	@SuppressWarnings("unchecked")
	<T extends EObject> T model(String path) {
		return (T) load(path).getContents().get(0);
	}

	List<Issue> validate(String path) {
		Resource resource = load(path);
		return IResourceServiceProvider.Registry.INSTANCE.getResourceServiceProvider(resource.getURI()).getResourceValidator()
				.validate(resource, CheckMode.ALL, CancelIndicator.NullImpl);
	}
}
