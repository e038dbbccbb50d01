package org.robolanes.edit;

import java.util.Set;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.robolanes.NamedElement;
import org.robolanes.Sequence;

/** Names the lane diagrams (studio and Sirius viewpoint) give or accept: identifiers of the sequence language, unique in the sequence. */
public final class SequenceNames {

	private static final Pattern IDENTIFIER = Pattern.compile("[A-Za-z_][A-Za-z0-9_]*");
	private static final Set<String> KEYWORDS = Set.of("sequence", "for", "repeat", "times", "var", "after", "import", "true", "false");

	private SequenceNames() {
	}

	public static Set<String> taken(Sequence sequence) {
		return Stream.concat(sequence.getVariables().stream(), sequence.getActions().stream()).map(NamedElement::getName)
				.collect(Collectors.toSet());
	}

	/** Why a name cannot be used, or null if it can. */
	public static String problemWith(String name, Sequence sequence) {
		if (!IDENTIFIER.matcher(name).matches()) {
			return "A name starts with a letter or '_' and has only letters, digits and '_'.";
		}
		if (KEYWORDS.contains(name)) {
			return "'" + name + "' is a keyword of the sequence language.";
		}
		if (taken(sequence).contains(name)) {
			return "The sequence already has something named '" + name + "'.";
		}
		return null;
	}

	/** {@code moveTo1}, {@code moveTo2}, ...: the first free name made from a definition's name. */
	public static String fresh(String definition, Sequence sequence) {
		String base = Character.toLowerCase(definition.charAt(0)) + definition.substring(1);
		Set<String> taken = taken(sequence);
		for (int n = 1;; n++) {
			if (!taken.contains(base + n) && !KEYWORDS.contains(base + n)) {
				return base + n;
			}
		}
	}
}
