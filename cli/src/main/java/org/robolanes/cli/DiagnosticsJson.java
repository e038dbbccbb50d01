package org.robolanes.cli;

import java.util.List;
import java.util.stream.Collectors;

/** Diagnostics as a JSON array of objects, one per diagnostic, in the order of the text output. */
final class DiagnosticsJson {

	private DiagnosticsJson() {
	}

	static String toJson(List<Diagnostic> diagnostics) {
		return diagnostics.stream().map(DiagnosticsJson::object).collect(Collectors.joining(",\n  ", "[\n  ", "\n]"))
				.replace("[\n  \n]", "[]");
	}

	private static String object(Diagnostic d) {
		return "{\"file\": " + string(d.file()) + ", \"line\": " + d.line() + ", \"column\": " + d.column() + ", \"endLine\": "
				+ d.endLine() + ", \"endColumn\": " + d.endColumn() + ", \"severity\": " + string(d.severity()) + ", \"code\": "
				+ (d.code() == null ? "null" : string(d.code())) + ", \"message\": " + string(d.message()) + "}";
	}

	static String string(String value) {
		StringBuilder json = new StringBuilder("\"");
		for (char c : value.toCharArray()) {
			switch (c) {
				case '"' -> json.append("\\\"");
				case '\\' -> json.append("\\\\");
				case '\n' -> json.append("\\n");
				case '\r' -> json.append("\\r");
				case '\t' -> json.append("\\t");
				default -> {
					if (c < 0x20) {
						json.append(String.format("\\u%04x", (int) c));
					} else {
						json.append(c);
					}
				}
			}
		}
		return json.append('"').toString();
	}
}
