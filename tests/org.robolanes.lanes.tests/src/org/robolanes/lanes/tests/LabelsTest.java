package org.robolanes.lanes.tests;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robolanes.FloatLiteral;
import org.robolanes.RobolanesFactory;
import org.robolanes.edit.Labels;

/** Labels (diagrams, pictures, hovers) write values as the sequence language does. */
class LabelsTest {

	@ParameterizedTest
	@CsvSource({ "0.3, 0.3", "1, 1.0", "0.00001, 0.00001", "1e10, 10000000000.0", "-2.5, -2.5" })
	void floatsHaveADecimalPointAndNoExponent(double value, String label) {
		FloatLiteral literal = RobolanesFactory.eINSTANCE.createFloatLiteral();
		literal.setValue(value);
		assertEquals(label, Labels.expression(literal));
	}
}
