package org.robolanes.design.vsm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Hostile specifications: the .odesign reader refuses every DOCTYPE, so no external entity, external
 * DTD or entity expansion is ever looked at, and says so in a sentence.
 */
class VsmXmlTest {

	@TempDir
	Path folder;

	@Test
	void anExternalEntityNeverReadsTheFileItNames() throws IOException {
		Path secret = Files.writeString(folder.resolve("secret.txt"), "the content of a private file");
		String hostile = """
				<?xml version="1.0" encoding="UTF-8"?>
				<!DOCTYPE group [ <!ENTITY secret SYSTEM "%s"> ]>
				<description:Group xmlns:description="http://www.eclipse.org/sirius/description/1.1.0" name="&secret;"/>
				""".formatted(secret.toUri());
		assertRefused(hostile);
	}

	@Test
	void exponentialEntityExpansionIsRefusedBeforeItExpands() {
		StringBuilder entities = new StringBuilder("<!ENTITY lol0 \"lol\">");
		for (int level = 1; level <= 9; level++) {
			entities.append("<!ENTITY lol").append(level).append(" \"").append(("&lol" + (level - 1) + ";").repeat(10)).append("\">");
		}
		String billionLaughs = "<?xml version=\"1.0\"?><!DOCTYPE group [" + entities + "]>"
				+ "<description:Group xmlns:description=\"http://www.eclipse.org/sirius/description/1.1.0\" name=\"&lol9;\"/>";
		long started = System.nanoTime();
		assertRefused(billionLaughs);
		assertTrue(System.nanoTime() - started < 5_000_000_000L, "refused at once, not after expanding");
	}

	@Test
	void anExternalDtdIsNeverFetched() {
		assertRefused("""
				<?xml version="1.0"?>
				<!DOCTYPE group SYSTEM "http://127.0.0.1:9/evil.dtd">
				<description:Group xmlns:description="http://www.eclipse.org/sirius/description/1.1.0"/>
				""");
	}

	@Test
	void theShippedSpecificationNeedsNoneOfThat() throws IOException {
		String shipped = Specification.text();
		assertFalse(shipped.contains("<!DOCTYPE"));
		assertEquals("Group", Specification.parse(shipped).getDocumentElement().getLocalName());
	}

	private static void assertRefused(String text) {
		IOException refused = assertThrows(IOException.class, () -> Specification.parse(text));
		assertTrue(refused.getMessage().startsWith("Not a well-formed, self-contained .odesign: DOCTYPE is disallowed"), refused.getMessage());
	}
}
