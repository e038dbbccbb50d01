package org.robolanes.robotclass.conversion;

import java.util.Arrays;
import java.util.stream.Collectors;

import org.eclipse.xtext.common.services.DefaultTerminalConverters;
import org.eclipse.xtext.conversion.IValueConverter;
import org.eclipse.xtext.conversion.ValueConverter;
import org.eclipse.xtext.conversion.ValueConverterException;
import org.eclipse.xtext.nodemodel.INode;
import org.robolanes.TimeUnit;
import org.robolanes.edit.Labels;

/**
 * The numbers and units of durations, shared by both languages (their grammars have the same
 * {@code Decimal} and {@code TimeUnitName} rules): a unit must be one of ms, s and min.
 */
public class DurationValueConverters extends DefaultTerminalConverters {

	@ValueConverter(rule = "Decimal")
	public IValueConverter<Double> decimal() {
		return new IValueConverter<>() {
			@Override
			public Double toValue(String string, INode node) {
				double value = Double.parseDouble(string);
				if (Double.isInfinite(value)) {
					throw new ValueConverterException("The number " + abbreviated(string) + " is too large.", node, null);
				}
				return value;
			}

			@Override
			public String toString(Double value) {
				return Labels.decimal(value);
			}
		};
	}

	@ValueConverter(rule = "TimeUnitName")
	public IValueConverter<TimeUnit> timeUnit() {
		return new IValueConverter<>() {
			@Override
			public TimeUnit toValue(String string, INode node) {
				TimeUnit unit = TimeUnit.get(string);
				if (unit == null) {
					throw new ValueConverterException("Unknown unit of time '" + abbreviated(string) + "': write " + units() + ".", node, null);
				}
				return unit;
			}

			@Override
			public String toString(TimeUnit value) {
				return value.getLiteral();
			}
		};
	}

	private static String units() {
		return Arrays.stream(TimeUnit.values()).map(TimeUnit::getLiteral).collect(Collectors.joining(", ")).replaceAll(", ([^,]*)$", " or $1");
	}

	protected static String abbreviated(String text) {
		return text.length() <= 24 ? text : text.substring(0, 12) + "…(" + text.length() + " characters)";
	}
}
