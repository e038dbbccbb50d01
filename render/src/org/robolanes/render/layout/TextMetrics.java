package org.robolanes.render.layout;

/**
 * How wide text is in DejaVu Sans, the font the editor and the pictures use: the advance widths of
 * its printable ASCII characters, in font units (2,048 to the em), read from the font. The server
 * lays out the diagram with these, so the browser need not measure every label first (which would
 * cost a second round trip of the whole diagram on every edit).
 */
public final class TextMetrics {

	private static final double UNITS_PER_EM = 2048;

	/** Characters 32 (space) to 126 (~), regular. */
	private static final int[] REGULAR = { //
			651, 821, 942, 1716, 1303, 1946, 1597, 563, 799, 799, 1024, 1716, 651, 739, 651, 690, 1303, 1303, 1303, //
			1303, 1303, 1303, 1303, 1303, 1303, 1303, 690, 690, 1716, 1716, 1716, 1087, 2048, 1401, 1405, 1430, 1577, 1294, //
			1178, 1587, 1540, 604, 604, 1343, 1141, 1767, 1532, 1612, 1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, //
			1251, 1403, 799, 690, 799, 1716, 1024, 1024, 1255, 1300, 1126, 1300, 1260, 721, 1300, 1298, 569, 569, 1186, //
			569, 1995, 1298, 1253, 1300, 1300, 842, 1067, 803, 1298, 1212, 1675, 1212, 1212, 1075, 1303, 690, 1303, 1716 };

	/** Characters 32 (space) to 126 (~), bold. */
	private static final int[] BOLD = { //
			713, 934, 1067, 1716, 1425, 2052, 1786, 627, 936, 936, 1071, 1716, 778, 850, 778, 748, 1425, 1425, 1425, //
			1425, 1425, 1425, 1425, 1425, 1425, 1425, 819, 819, 1716, 1716, 1716, 1188, 2048, 1585, 1561, 1503, 1700, 1399, //
			1399, 1681, 1714, 762, 762, 1587, 1305, 2038, 1714, 1741, 1501, 1741, 1577, 1475, 1397, 1663, 1585, 2259, 1579, //
			1483, 1485, 936, 748, 936, 1716, 1024, 1024, 1382, 1466, 1214, 1466, 1389, 891, 1466, 1458, 702, 702, 1362, //
			702, 2134, 1458, 1407, 1466, 1466, 1010, 1219, 979, 1458, 1335, 1892, 1321, 1335, 1192, 1458, 748, 1458, 1716 };

	/** Every character of DejaVu Sans Mono has the same advance. */
	private static final int MONO = 1233;

	/** Other characters (accented letters, symbols) are taken as wide as an 'M'; boxes err on the wide side. */
	private static final int OTHER = 1767;

	private TextMetrics() {
	}

	public static double width(String text, double size, boolean bold) {
		int[] widths = bold ? BOLD : REGULAR;
		long units = 0;
		for (int i = 0; i < text.length(); i++) {
			char c = text.charAt(i);
			units += c >= 32 && c < 127 ? widths[c - 32] : OTHER;
		}
		return units * size / UNITS_PER_EM;
	}

	public static double monospacedWidth(String text, double size) {
		return text.codePointCount(0, text.length()) * MONO * size / UNITS_PER_EM;
	}
}
