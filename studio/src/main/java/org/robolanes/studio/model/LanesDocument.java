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
 * and the model is parsed again from it, right away or, after an edit, once the diagram is out;
 * undo swaps the text back. What the file held when it was
 * last read or written is remembered, to notice when someone else changes it.
 */
public final class LanesDocument {

	private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss-SSS");

	private final Path file;
	private final XtextResource resource;
	private String text;
	/** The text the resource was last parsed from: it differs from {@link #text} after {@link #edited}. */
	private String parsedText;
	/** Counts the changes of the model, so that what refers to its elements knows when to look again. */
	private int version;
	private String savedText;
	private FileTime savedStamp;

	private LanesDocument(Path file, XtextResource resource, String text, FileTime stamp) {
		this.file = file;
		this.resource = resource;
		this.text = text;
		this.parsedText = text;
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

	/** The resource, parsed from the current text (its node model is needed for positions in the text). */
	public XtextResource resource() {
		ensureParsed();
		return resource;
	}

	/** Changes whenever the model does: elements looked up in an older version may be gone. */
	public int version() {
		return version;
	}

	/**
	 * The sequence, or null when the text does not even parse into one. After {@link #edited} it is
	 * the edited model, which says what the text says, before that text is parsed.
	 */
	public Sequence sequence() {
		return resource.getContents().isEmpty() ? null : (Sequence) resource.getContents().get(0);
	}

	/**
	 * Takes the text of an edit whose model change has already been made ({@link SequenceEditor}'s):
	 * the model says what the text says, so parsing it can wait until positions in the text are
	 * needed ({@link #resource()}, {@link #validate}), which is after the edit's diagram has gone to
	 * the client.
	 */
	public void edited(String newText) {
		text = newText;
		version++;
	}

	/**
	 * Replaces the text and parses it again: only the part that differs, where Xtext's partial parser
	 * can (a diagram edit usually changes a line or two of a long file); it parses everything when it
	 * cannot.
	 */
	public void setText(String newText) {
		// An edit not yet parsed has changed the model: the region that differs is found from its text.
		ensureParsed();
		text = newText;
		ensureParsed();
	}

	/** Parses the part of the text that differs from what the resource was parsed from, if any. */
	void ensureParsed() {
		if (parsedText.equals(text)) {
			return;
		}
		int start = 0;
		int shorter = Math.min(parsedText.length(), text.length());
		while (start < shorter && parsedText.charAt(start) == text.charAt(start)) {
			start++;
		}
		int end = 0;
		while (end < shorter - start && parsedText.charAt(parsedText.length() - 1 - end) == text.charAt(text.length() - 1 - end)) {
			end++;
		}
		resource.update(start, parsedText.length() - start - end, text.substring(start, text.length() - end));
		parsed();
	}

	/** Parses all of the text again: the model is as the text says, whatever was done to it. */
	public void reparse() {
		try {
			resource.reparse(text);
			parsed();
		} catch (IOException cannotHappen) {
			throw new IllegalStateException("Re-parsing text in memory failed", cannotHappen);
		}
	}

	/** The resource now holds the model of the text: its references are resolved once, here. */
	private void parsed() {
		EcoreUtil.resolveAll(resource);
		parsedText = text;
		version++;
	}

	/** The diagnostics of the current text, exactly those of {@code robolanes validate}. */
	public List<Issue> validate(IResourceValidator validator) {
		return validator.validate(resource(), CheckMode.ALL, CancelIndicator.NullImpl);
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
