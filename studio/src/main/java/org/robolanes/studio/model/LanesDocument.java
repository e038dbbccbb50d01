package org.robolanes.studio.model;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.List;

import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.util.EcoreUtil;
import org.eclipse.xtext.resource.XtextResource;
import org.eclipse.xtext.resource.XtextResourceSet;
import org.eclipse.xtext.util.CancelIndicator;
import org.eclipse.xtext.validation.CheckMode;
import org.eclipse.xtext.validation.IResourceValidator;
import org.eclipse.xtext.validation.Issue;
import org.robolanes.Sequence;
import org.robolanes.studio.files.AtomicFile;

/**
 * The .lanes file a diagram edits. Its text is the truth: every edit replaces the text (a whole new
 * version, made by {@link SequenceEditor} so that untouched parts keep their comments and layout)
 * and the model is parsed again from it; undo swaps the text back. What the file held when it was
 * last read or written is remembered, to notice when someone else changes it.
 */
public final class LanesDocument {

	private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss-SSS");

	private final Path file;
	private final XtextResource resource;
	private String text;
	private String savedText;
	private FileTime savedStamp;

	private LanesDocument(Path file, XtextResource resource, String text, FileTime stamp) {
		this.file = file;
		this.resource = resource;
		this.text = text;
		this.savedText = text;
		this.savedStamp = stamp;
	}

	/** Reads the file into a new resource of the given resource set (which sees the robot classes beside it). */
	public static LanesDocument open(Path file, XtextResourceSet resourceSet) throws IOException {
		String text = Files.readString(file, StandardCharsets.UTF_8);
		XtextResource resource = (XtextResource) resourceSet.createResource(URI.createFileURI(file.toAbsolutePath().normalize().toString()));
		resource.reparse(text);
		EcoreUtil.resolveAll(resource);
		return new LanesDocument(file, resource, text, Files.getLastModifiedTime(file));
	}

	public Path file() {
		return file;
	}

	public String text() {
		return text;
	}

	public XtextResource resource() {
		return resource;
	}

	/** The sequence, or null when the text does not even parse into one. */
	public Sequence sequence() {
		return resource.getContents().isEmpty() ? null : (Sequence) resource.getContents().get(0);
	}

	/**
	 * Replaces the text and parses it again: only the part that differs, where Xtext's partial parser
	 * can (a diagram edit usually changes a line or two of a long file); it parses everything when it
	 * cannot. The model must be as the old text says, or changed only as the new text says.
	 */
	public void setText(String newText) {
		String oldText = text;
		int start = 0;
		int shorter = Math.min(oldText.length(), newText.length());
		while (start < shorter && oldText.charAt(start) == newText.charAt(start)) {
			start++;
		}
		int end = 0;
		while (end < shorter - start && oldText.charAt(oldText.length() - 1 - end) == newText.charAt(newText.length() - 1 - end)) {
			end++;
		}
		text = newText;
		resource.update(start, oldText.length() - start - end, newText.substring(start, newText.length() - end));
		EcoreUtil.resolveAll(resource);
	}

	/** Parses all of the text again: the model is as the text says, whatever was done to it. */
	public void reparse() {
		try {
			resource.reparse(text);
			EcoreUtil.resolveAll(resource);
		} catch (IOException cannotHappen) {
			throw new IllegalStateException("Re-parsing text in memory failed", cannotHappen);
		}
	}

	/** The diagnostics of the current text, exactly those of {@code robolanes validate}. */
	public List<Issue> validate(IResourceValidator validator) {
		return validator.validate(resource, CheckMode.ALL, CancelIndicator.NullImpl);
	}

	/** Whether the text differs from what the file held when last read or written. */
	public boolean isDirty() {
		return !text.equals(savedText);
	}

	/** Whether the file changed on disk since it was last read or written here. */
	public boolean changedOnDisk() throws IOException {
		return Files.exists(file) && !Files.getLastModifiedTime(file).equals(savedStamp)
				&& !Files.readString(file, StandardCharsets.UTF_8).equals(savedText);
	}

	public String diskText() throws IOException {
		return Files.readString(file, StandardCharsets.UTF_8);
	}

	/**
	 * Writes the text to the file atomically. If someone else changed the file since it was read or
	 * last saved here, their version is first kept beside it ({@code x.lanes.on-disk-<time>}, returned;
	 * null if nothing needed keeping). That check runs at the last moment, once the new text is on disk
	 * and just before it replaces the file, so that a write racing the save is kept too.
	 */
	public Path save() throws IOException {
		Path[] kept = { null };
		AtomicFile.write(file, text, () -> {
			if (changedOnDisk()) {
				kept[0] = file.resolveSibling(file.getFileName() + ".on-disk-" + LocalDateTime.now().format(STAMP));
				AtomicFile.write(kept[0], diskText());
			}
		});
		markSaved(text);
		return kept[0];
	}

	/** Records that the file now holds {@code written} (after a save or a reload). */
	void markSaved(String written) throws IOException {
		savedText = written;
		savedStamp = Files.getLastModifiedTime(file);
	}
}
