<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>SeisComP</Source>
  <Sender>ODC</Sender>
  <Module/>
  <ModuleURI/>
  <Created>2024-03-12T12:06:23.035107Z</Created>
  <Network code="SL" startDate="1970-01-01T00:00:00.000000Z">
    <Description>Seismic Network of the Republic of Slovenia</Description>
    <Station code="BOJS" startDate="2004-02-17T00:00:00.000000Z">
      <Latitude unit="DEGREES">45.5043</Latitude>
      <Longitude unit="DEGREES">15.2518</Longitude>
      <Elevation>252.0</Elevation>
      <Site>
        <Name>Bojanci, SL</Name>
      </Site>
      <CreationDate>2004-02-17T00:00:00.000000Z</CreationDate>
      <Channel code="LHZ" startDate="2020-09-03T00:00:00.000000Z" locationCode="">
        <Comment id="1">
          <Value>1001 6309</Value>
        </Comment>
        <Latitude unit="DEGREES">45.5043</Latitude>
        <Longitude unit="DEGREES">15.2518</Longitude>
        <Elevation>252.0</Elevation>
        <Depth>0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <SampleRate unit="SAMPLES/S">1.0</SampleRate>
        <SampleRateRatio>
          <NumberSamples>1</NumberSamples>
          <NumberSeconds>1</NumberSeconds>
        </SampleRateRatio>
        <Sensor resourceId="Sensor/20210521090837.450331.488">
          <Type>V</Type>
          <Description>Nanometrics Trillium 360 sec Response/Quanterra 33</Description>
          <Model>V</Model>
        </Sensor>
        <DataLogger resourceId="Datalogger/20210521090837.450249.487"/>
        <Response>
          <InstrumentSensitivity>
            <Value>1.84549</Value>
            <Frequency>50.0</Frequency>
            <InputUnits>
              <Name>nm/s</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros name="ResponsePAZ/20210521090837.449313.479" resourceId="ResponsePAZ/20210521090837.449313.479">
              <InputUnits>
                <Name>nm/s</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>8.57196e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.0</NormalizationFrequency>
              <Zero number="10">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="11">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="12">
                <Real>-160.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="13">
                <Real>-350.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="14">
                <Real>-3079.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real>-0.01189</Real>
                <Imaginary>-0.01189</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-0.01189</Real>
                <Imaginary>0.01189</Imaginary>
              </Pole>
              <Pole number="2">
                <Real>-146.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-360.0</Real>
                <Imaginary>-405.0</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-360.0</Real>
                <Imaginary>405.0</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-1234.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-4900.0</Real>
                <Imaginary>-5200.0</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-4900.0</Real>
                <Imaginary>5200.0</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-7200.0</Real>
                <Imaginary>-1700.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-7200.0</Real>
                <Imaginary>1700.0</Imaginary>
              </Pole>
            </PolesZeros>
            <Decimation>
              <InputSampleRate unit="HERTZ">0.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.1e-06</Value>
              <Frequency>0.02</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">1.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677700.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR name="ResponseFIR/20210521090837.449483.480" resourceId="ResponseFIR/20210521090837.449483.480">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>-1.22004e-16</NumeratorCoefficient>
              <NumeratorCoefficient>3.37278e-11</NumeratorCoefficient>
              <NumeratorCoefficient>-3.19094e-07</NumeratorCoefficient>
              <NumeratorCoefficient>1.26313e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.48491e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00332199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00108323</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00624046</NumeratorCoefficient>
              <NumeratorCoefficient>0.0126566</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0157663</NumeratorCoefficient>
              <NumeratorCoefficient>0.00956762</NumeratorCoefficient>
              <NumeratorCoefficient>0.010711</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0456425</NumeratorCoefficient>
              <NumeratorCoefficient>0.0897523</NumeratorCoefficient>
              <NumeratorCoefficient>-0.132437</NumeratorCoefficient>
              <NumeratorCoefficient>0.155289</NumeratorCoefficient>
              <NumeratorCoefficient>0.812371</NumeratorCoefficient>
              <NumeratorCoefficient>0.185415</NumeratorCoefficient>
              <NumeratorCoefficient>-0.140609</NumeratorCoefficient>
              <NumeratorCoefficient>0.0897083</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0424397</NumeratorCoefficient>
              <NumeratorCoefficient>0.00714001</NumeratorCoefficient>
              <NumeratorCoefficient>0.0121051</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0169307</NumeratorCoefficient>
              <NumeratorCoefficient>0.0127735</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00586424</NumeratorCoefficient>
              <NumeratorCoefficient>0.000645177</NumeratorCoefficient>
              <NumeratorCoefficient>0.00348713</NumeratorCoefficient>
              <NumeratorCoefficient>-8.53058e-05</NumeratorCoefficient>
              <NumeratorCoefficient>2.29713e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-2.2583e-07</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">1.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.02</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
