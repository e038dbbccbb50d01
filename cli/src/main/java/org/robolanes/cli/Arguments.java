package org.robolanes.cli;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/** A command's arguments: options with a value ({@code -o DIR} or {@code -o=DIR}), flags, and the rest. */
record Arguments(Map<String, List<String>> values, List<String> flags, List<String> positional) {

	static Arguments parse(List<String> arguments, List<String> valued, List<String> flagNames) {
		Map<String, List<String>> values = new LinkedHashMap<>();
		List<String> flags = new ArrayList<>();
		List<String> positional = new ArrayList<>();
		for (int i = 0; i < arguments.size(); i++) {
			String argument = arguments.get(i);
			String name = argument.contains("=") && argument.startsWith("-") ? argument.substring(0, argument.indexOf('=')) : argument;
			if (valued.contains(name)) {
				String value;
				if (!name.equals(argument)) {
					value = argument.substring(name.length() + 1);
				} else if (i + 1 < arguments.size()) {
					value = arguments.get(++i);
				} else {
					throw new UsageException(name + " needs a value.");
				}
				values.computeIfAbsent(name, k -> new ArrayList<>()).add(value);
			} else if (flagNames.contains(argument)) {
				flags.add(argument);
			} else if (argument.startsWith("-") && argument.length() > 1) {
				List<String> known = new ArrayList<>(valued);
				known.addAll(flagNames);
				throw new UsageException("Unknown option '" + argument + "'. Options: " + String.join(", ", known) + ".");
			} else {
				positional.add(argument);
			}
		}
		return new Arguments(values, flags, positional);
	}

	Optional<String> value(String name) {
		List<String> given = values.getOrDefault(name, List.of());
		if (given.size() > 1) {
			throw new UsageException(name + " is given " + given.size() + " times; give it once.");
		}
		return given.stream().findFirst();
	}

	List<String> values(String name) {
		return values.getOrDefault(name, List.of());
	}

	String required(String name, String sentence) {
		return value(name).orElseThrow(() -> new UsageException(sentence));
	}

	boolean flag(String name) {
		return flags.contains(name);
	}
}
