package org.robolanes.lanes.tests;

import org.eclipse.xtext.testing.InjectWith;
import org.eclipse.xtext.testing.extensions.InjectionExtension;
import org.eclipse.xtext.testing.formatter.FormatterTestHelper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

import com.google.inject.Inject;

/** The sequence formatter (editors' "format", and the layout of what the studio writes), on the syntax it must not mangle. */
@ExtendWith(InjectionExtension.class)
@InjectWith(LanesInjectorProvider.class)
class LanesFormattingTest {

	@Inject
	private FormatterTestHelper formatter;

	@Test
	void aFileWithWindowsLineEndsKeepsThem() {
		formatter.assertFormatted(request -> {
			request.setUseSerializer(false);
			request.setToBeFormatted("sequence Shift for Press {\r\n  stamp: Ram.Stamp()\r\n\r\n\r\n\r\n  lift: Ram.Lift()}\r\n");
			request.setExpectation("sequence Shift for Press {\r\n    stamp: Ram.Stamp()\r\n\r\n    lift: Ram.Lift()\r\n}\r\n");
		});
	}

	@Test
	void durationsAreWrittenAsTheReadmeWritesThem() {
		formatter.assertFormatted(request -> {
			request.setUseSerializer(false);
			request.setToBeFormatted("""
					sequence Shift for Press {
					    stamp: Ram.Stamp()   duration   0.5..3   s
					    lift:  Ram.Lift() -> lifted duration 250 ms   after   stamp
					    drop:  Ram.Drop() after   lift   duration 2  s
					}
					""");
			request.setExpectation("""
					sequence Shift for Press {
					    stamp: Ram.Stamp() duration 0.5 .. 3 s
					    lift:  Ram.Lift() -> lifted duration 250 ms after stamp
					    drop:  Ram.Drop() after lift duration 2 s
					}
					""");
		});
	}
}
