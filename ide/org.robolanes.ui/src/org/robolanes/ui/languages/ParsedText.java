package org.robolanes.ui.languages;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Map;

import org.eclipse.core.resources.IFile;
import org.eclipse.core.runtime.IPath;
import org.eclipse.emf.common.util.URI;
import org.eclipse.xtext.ide.server.Document;
import org.eclipse.xtext.resource.XtextResource;
import org.eclipse.xtext.resource.XtextResourceSet;

import com.google.inject.Injector;

/**
 * The text of an editor, parsed as its file would be: under the file's own location on disk, so
 * the robot classes beside a sequence (and those it imports) are found there, while the editor's
 * unsaved text is what is parsed. Each instance is a fresh resource set: nothing stale survives.
 */
public final class ParsedText {

	private final Injector injector;
	private final XtextResource resource;
	private final Document document;

	private ParsedText(Injector injector, XtextResource resource, String text) {
		this.injector = injector;
		this.resource = resource;
		this.document = new Document(1, text);
	}

	/** Parses {@code text} as the content of {@code file}; null if the file is not a RoboLanes file on disk. */
	public static ParsedText of(IFile file, String text) {
		IPath location = file.getLocation();
		if (location == null || !RoboLanesLanguages.isRoboLanesFile(file)) {
			return null;
		}
		Injector injector = RoboLanesLanguages.injector(file.getFileExtension());
		XtextResourceSet resourceSet = injector.getInstance(XtextResourceSet.class);
		XtextResource resource = (XtextResource) resourceSet.createResource(URI.createFileURI(location.toOSString()));
		try {
			resource.load(new ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8)), Map.of(XtextResource.OPTION_ENCODING, "UTF-8"));
		} catch (IOException e) {
			throw new UncheckedIOException(e);
		}
		return new ParsedText(injector, resource, text);
	}

	public <T> T service(Class<T> type) {
		return injector.getInstance(type);
	}

	public XtextResource resource() {
		return resource;
	}

	/** The text as the IDE services see it (offsets and LSP positions). */
	public Document document() {
		return document;
	}

	/** The file's URI as the services name it in their parameters. */
	public String uri() {
		return resource.getURI().toString();
	}
}
