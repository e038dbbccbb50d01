package org.robolanes.lanes.conversion;

import org.eclipse.xtext.conversion.IValueConverter;
import org.eclipse.xtext.conversion.ValueConverter;
import org.eclipse.xtext.conversion.ValueConverterException;
import org.eclipse.xtext.nodemodel.INode;
import org.robolanes.edit.Labels;
import org.robolanes.robotclass.conversion.DurationValueConverters;

/** Number literals: range-checked ints, and floats always written with a decimal point; durations as in robot classes. */
public class LanesValueConverters extends DurationValueConverters {

	@ValueConverter(rule = "IntValue")
	public IValueConverter<Integer> intValue() {
		return checkedInt();
	}

	/** Also the repeat count: "For input string" is no message for a user. */
	@Override
	@ValueConverter(rule = "INT")
	public IValueConverter<Integer> INT() {
		return checkedInt();
	}

	private static IValueConverter<Integer> checkedInt() {
		return new IValueConverter<>() {
			@Override
			public Integer toValue(String string, INode node) {
				try {
					return Integer.valueOf(string);
				} catch (NumberFormatException tooLarge) {
					throw new ValueConverterException("The number " + abbreviated(string) + " does not fit in an int (from "
							+ Integer.MIN_VALUE + " to " + Integer.MAX_VALUE + ").", node, null);
				}
			}

			@Override
			public String toString(Integer value) {
				return value.toString();
			}
		};
	}

	@ValueConverter(rule = "FloatValue")
	public IValueConverter<Double> floatValue() {
		return new IValueConverter<>() {
			@Override
			public Double toValue(String string, INode node) {
				double value = Double.parseDouble(string);
				if (Double.isInfinite(value)) {
					throw new ValueConverterException("The number " + abbreviated(string) + " is too large for a float.", node, null);
				}
				return value;
			}

			@Override
			public String toString(Double value) {
				return Labels.floatLiteral(value);
			}
		};
	}
}
