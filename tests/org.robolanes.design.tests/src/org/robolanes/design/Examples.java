package org.robolanes.design;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.resource.IResourceServiceProvider;
import org.eclipse.xtext.resource.XtextResourceSet;
import org.eclipse.xtext.util.CancelIndicator;
import org.eclipse.xtext.validation.CheckMode;
import org.eclipse.xtext.validation.Issue;
import org.robolanes.lanes.LanesStandaloneSetup;

import com.google.inject.Injector;

/** The shipped examples, loaded and validated through the sequence language as the command line does. */
public final class Examples {

	private static final class Languages {
		static final Injector INJECTOR = LanesStandaloneSetup.doSetup();
	}

	private Examples() {
	}

	public static Path folder() {
		return Path.of(System.getProperty("robolanes.root", "../..")).resolve("examples");
	}

	/** Every {@code .lanes} file under examples/, the broken ones included. */
	public static List<Path> sequences() {
		try (Stream<Path> files = Files.walk(folder())) {
			return files.filter(file -> file.toString().endsWith(".lanes")).sorted().toList();
		} catch (IOException e) {
			throw new UncheckedIOException(e);
		}
	}

	/** A file in a resource set of its own, with whatever it refers to. */
	public static Resource load(Path file) {
		return newResourceSet().getResource(URI.createFileURI(file.toAbsolutePath().toString()), true);
	}

	public static XtextResourceSet newResourceSet() {
		return Languages.INJECTOR.getInstance(XtextResourceSet.class);
	}

	public static List<Issue> validate(Resource resource) {
		return IResourceServiceProvider.Registry.INSTANCE.getResourceServiceProvider(resource.getURI()).getResourceValidator()
				.validate(resource, CheckMode.ALL, CancelIndicator.NullImpl);
	}
}
