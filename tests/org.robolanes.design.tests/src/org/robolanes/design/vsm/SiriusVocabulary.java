package org.robolanes.design.vsm;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The classes of Sirius's specification meta-model that a viewpoint specification uses, with their
 * features, read from {@code sirius-metamodel.txt} (which says where it was taken from). It stands in
 * for Sirius's own ecores, which are not installable here.
 */
final class SiriusVocabulary {

	enum Kind {
		ATTRIBUTE, CONTAINS, REFERS
	}

	/** A feature; {@code type} is a class or enumeration name ({@code diagram.ContainerLayout}), or null for a plain attribute. */
	record Feature(String name, Kind kind, String type, boolean many, boolean required) {
	}

	record SiriusClass(String name, Set<String> supertypes, Map<String, Feature> features) {
		boolean isA(String type) {
			return name.equals(type) || supertypes.contains(type);
		}

		/** {@code SquareDescription} for {@code diagram.description.style.SquareDescription}. */
		String simpleName() {
			return name.substring(name.lastIndexOf('.') + 1);
		}
	}

	private final Map<String, String> packagesByUri = new HashMap<>();
	private final Map<String, SiriusClass> classes = new HashMap<>();
	private final Map<String, List<String>> enums = new HashMap<>();
	private Set<String> systemColors = Set.of();

	/** The vocabulary shipped beside this class. */
	static SiriusVocabulary shipped() {
		try (InputStream in = SiriusVocabulary.class.getResourceAsStream("sirius-metamodel.txt")) {
			return new SiriusVocabulary(new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8)).lines().toList());
		} catch (IOException e) {
			throw new UncheckedIOException(e);
		}
	}

	private SiriusVocabulary(List<String> lines) {
		String currentClass = null;
		for (String line : lines) {
			String[] words = line.strip().split("\\s+");
			if (line.isBlank() || line.startsWith("#")) {
				continue;
			}
			switch (words[0]) {
				case "package" -> packagesByUri.put(words[2], words[1]);
				case "class" -> {
					currentClass = words[1];
					Set<String> supertypes = words.length > 3 ? Set.of(Arrays.copyOfRange(words, 3, words.length)) : Set.of();
					classes.put(currentClass, new SiriusClass(currentClass, supertypes, new LinkedHashMap<>()));
				}
				case "attribute", "contains", "refers" -> {
					List<String> rest = Arrays.asList(words).subList(2, words.length);
					String type = rest.isEmpty() || rest.get(0).equals("many") || rest.get(0).equals("required") ? null : rest.get(0);
					Feature feature = new Feature(words[1], Kind.valueOf(words[0].equals("attribute") ? "ATTRIBUTE" : words[0].toUpperCase()),
							type, rest.contains("many"), rest.contains("required"));
					classes.get(currentClass).features().put(feature.name(), feature);
				}
				case "enum" -> enums.put(words[1], List.of(Arrays.copyOfRange(words, 2, words.length)));
				case "colors" -> systemColors = Set.of(Arrays.copyOfRange(words, 1, words.length));
				default -> throw new IllegalArgumentException("sirius-metamodel.txt: cannot read the line '" + line + "'");
			}
		}
	}

	/** {@code diagram.description.style.SquareDescription} for namespace URI and class name, or null for an unknown package. */
	String className(String namespaceUri, String simpleName) {
		String pkg = packagesByUri.get(namespaceUri);
		return pkg == null ? null : pkg + "." + simpleName;
	}

	SiriusClass get(String className) {
		return classes.get(className);
	}

	/** The literals of an enumeration, or null when the type is not one. */
	List<String> literals(String type) {
		return enums.get(type);
	}

	boolean isSystemColor(String name) {
		return systemColors.contains(name);
	}
}
