package org.robolanes.lanes.scoping;

import org.eclipse.emf.common.util.URI;

/**
 * What a sequence may import: robot-class files on the same storage as the sequence (a file beside
 * it on disk, a resource of the same workspace). Anything else is refused before it is opened, so an
 * import never makes RoboLanes fetch a URL or read another kind of file (an XMI file, whose XML
 * could name external entities).
 */
public final class ImportedFiles {

	private ImportedFiles() {
	}

	/** The import path resolved against the importing file, as the linker opens it. */
	public static URI resolve(URI importing, String path) {
		URI uri = URI.createURI(path);
		return importing.isHierarchical() && !importing.isRelative() && uri.isRelative() ? uri.resolve(importing) : uri;
	}

	/** Why the path may not be imported, as a sentence; null when it may. */
	public static String refusal(URI importing, String path) {
		URI resolved;
		try {
			resolved = resolve(importing, path);
		} catch (IllegalArgumentException malformed) {
			return "'" + path + "' is not a file path.";
		}
		if (!java.util.Objects.equals(resolved.scheme(), importing.scheme())) {
			return "Imports name files relative to this one; '" + path + "' is not such a file.";
		}
		if (!LanesGlobalScopeProvider.ROBOT_CLASS_EXTENSION.equals(resolved.fileExtension())) {
			return "Only robot classes can be imported; '" + path + "' is not a ." + LanesGlobalScopeProvider.ROBOT_CLASS_EXTENSION + " file.";
		}
		return null;
	}
}
