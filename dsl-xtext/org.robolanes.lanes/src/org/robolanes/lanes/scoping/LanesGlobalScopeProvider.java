package org.robolanes.lanes.scoping;

import java.io.File;
import java.util.LinkedHashSet;
import java.util.Set;

import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.resource.IResourceDescription;
import org.eclipse.xtext.scoping.impl.ImportUriGlobalScopeProvider;
import org.eclipse.xtext.util.IAcceptor;
import org.eclipse.xtext.util.IResourceScopeCache;

import com.google.inject.Inject;

/**
 * What a sequence sees beyond itself: every robot class in its own folder, plus the files it imports
 * with {@code import "path/to/x.robotclass"} (relative to the sequence). Files of other folders stay
 * out of sight even when an editor or a build has them loaded. Imports that {@link ImportedFiles}
 * refuses are never opened (the validator reports them).
 */
public class LanesGlobalScopeProvider extends ImportUriGlobalScopeProvider {

	public static final String ROBOT_CLASS_EXTENSION = "robotclass";

	@Inject
	private IResourceScopeCache cache;

	@Override
	protected LinkedHashSet<URI> getImportedUris(Resource resource) {
		return cache.get(LanesGlobalScopeProvider.class.getName(), resource, () -> {
			LinkedHashSet<URI> uris = new LinkedHashSet<>(super.getImportedUris(resource));
			uris.addAll(robotClassesBeside(resource));
			return uris;
		});
	}

	@Override
	protected IAcceptor<String> createURICollector(Resource resource, Set<URI> collectInto) {
		IAcceptor<String> all = super.createURICollector(resource, collectInto);
		return path -> {
			if (path != null && ImportedFiles.refusal(resource.getURI(), path) == null) {
				all.accept(path);
			}
		};
	}

	/** The robot-class files in the resource's folder: those indexed, and for files on disk those in the folder. */
	private LinkedHashSet<URI> robotClassesBeside(Resource resource) {
		LinkedHashSet<URI> siblings = new LinkedHashSet<>();
		URI folder = resource.getURI().trimSegments(1);
		for (IResourceDescription description : getResourceDescriptions(resource).getAllResourceDescriptions()) {
			URI uri = description.getURI();
			if (ROBOT_CLASS_EXTENSION.equals(uri.fileExtension()) && uri.trimSegments(1).equals(folder)) {
				siblings.add(uri);
			}
		}
		if (folder.isFile()) {
			File[] files = new File(folder.toFileString()).listFiles((dir, name) -> name.endsWith("." + ROBOT_CLASS_EXTENSION));
			if (files != null) {
				for (File file : files) {
					// Named after the resource's own URI, so that a file the index holds (a language server
					// writes file:///, the command line file:/) is not loaded a second time from disk.
					if (file.isFile()) {
						siblings.add(folder.appendSegment(URI.encodeSegment(file.getName(), false)));
					}
				}
			}
		}
		return siblings;
	}
}
